#pragma once
// Integer helpers every kernel uses, so each rounding and saturation is written one way:
// round first (add half an LSB, shift), saturate second.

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

// floor(sqrt(x)), two bits per step, 32 bounded steps: a fully pipelinable square root.
inline std::uint64_t isqrt(std::uint64_t x) {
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

// Index of the highest set bit (0 for x == 0), bounded loop.
inline int highest_bit(std::uint64_t x) {
  int msb = 0;
highest_bit_loop:
  for (int i = 0; i < 64; ++i) {
    if ((x >> i) & 1) msb = i;
  }
  return msb;
}

}  // namespace erp::hw
