#pragma once
// Integer helpers every kernel uses, so each rounding and saturation is written one way:
// round first (add half an LSB, shift), saturate second.

#include <cmath>
#include <cstdint>

namespace erp::hw {

// x / 2^s rounded half up (s > 0), or x * 2^-s (s <= 0). Arithmetic shift, so negative values
// round towards +infinity at exact halves, as a hardware adder-and-shift does.
inline std::int64_t round_shift(std::int64_t x, int s) {
  if (s <= 0) return x * (std::int64_t{1} << -s);
  return (x + (std::int64_t{1} << (s - 1))) >> s;
}

// Clamp to the unsigned range of `bits` bits: [0, 2^bits - 1].
inline std::int64_t saturate_unsigned(std::int64_t x, int bits) {
  const std::int64_t max = (std::int64_t{1} << bits) - 1;
  return x < 0 ? 0 : (x > max ? max : x);
}

inline std::int64_t full_scale(int bits) { return (std::int64_t{1} << bits) - 1; }

// floor(v / 2) for any sign (C++ division truncates towards zero).
inline int floor_half(int v) { return v >= 0 ? v / 2 : -((1 - v) / 2); }

// floor(sqrt(x)), two bits per step, 32 bounded steps: a fully pipelinable square root.
inline std::uint64_t isqrt_steps(std::uint64_t x) {
  std::uint64_t root = 0;
  std::uint64_t bit = std::uint64_t{1} << 62;
isqrt_loop:
  for (int i = 0; i < 32; ++i) {
    if (x >= root + bit) {
      x -= root + bit;
      root = (root >> 1) + bit;
    } else {
      root >>= 1;
    }
    bit >>= 2;
  }
  return root;
}

// Index of the highest set bit (0 for x == 0), bounded loop: a priority encoder.
inline int highest_bit_steps(std::uint64_t x) {
  int msb = 0;
highest_bit_loop:
  for (int i = 0; i < 64; ++i) {
    if ((x >> i) & 1) msb = i;
  }
  return msb;
}

// Synthesis builds the bounded loops above. C simulation computes the same integers faster,
// as the shader runs once per visible sample of every golden frame; FixedHelpers in
// tests/test_golden.cpp holds the two equal on every boundary.
inline std::uint64_t isqrt(std::uint64_t x) {
#ifdef __SYNTHESIS__
  return isqrt_steps(x);
#else
  // The double root is within one of floor(sqrt(x)); the products stay below 2^64.
  std::uint64_t root = static_cast<std::uint64_t>(std::sqrt(static_cast<double>(x)));
  if (root > 0xFFFFFFFFull) root = 0xFFFFFFFFull;
  while (root * root > x) --root;
  while (root < 0xFFFFFFFFull && (root + 1) * (root + 1) <= x) ++root;
  return root;
#endif
}

inline int highest_bit(std::uint64_t x) {
#ifdef __SYNTHESIS__
  return highest_bit_steps(x);
#else
  return x == 0 ? 0 : 63 - __builtin_clzll(x);
#endif
}

}  // namespace erp::hw
