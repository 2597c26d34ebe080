#pragma once
// Exact rationals for the testbenches' reference models (test code only): a value is
// num / den in 128-bit integers, den > 0, so a kernel's output can be compared with the exact
// result of its definition and held to the rounding bound it promises, rather than to a copy
// of its own rounding steps.

#include <cstdint>

namespace erp::tb {

using i128 = __int128;

struct Exact {
  i128 num = 0, den = 1;

  static Exact ratio(i128 num, i128 den) { return den < 0 ? Exact{-num, -den} : Exact{num, den}; }
  static Exact of(i128 v) { return {v, 1}; }
  // v / 2^bits
  static Exact scaled(i128 v, int bits) { return {v, static_cast<i128>(1) << bits}; }
};

inline Exact operator+(Exact a, Exact b) { return {a.num * b.den + b.num * a.den, a.den * b.den}; }
inline Exact operator-(Exact a, Exact b) { return {a.num * b.den - b.num * a.den, a.den * b.den}; }
inline Exact operator*(Exact a, Exact b) { return {a.num * b.num, a.den * b.den}; }
inline bool operator<(Exact a, Exact b) { return a.num * b.den < b.num * a.den; }
inline bool operator>(Exact a, Exact b) { return b < a; }

inline Exact clamp(Exact x, Exact lo, Exact hi) { return x < lo ? lo : (x > hi ? hi : x); }
inline Exact abs(Exact x) { return x.num < 0 ? Exact{-x.num, x.den} : x; }

// |got - exact| <= bound
inline bool within(i128 got, Exact exact, Exact bound) {
  return !(abs(Exact::of(got) - exact) > bound);
}

// Printable for failure messages (double precision is plenty there).
inline double approx(Exact x) { return static_cast<double>(x.num) / static_cast<double>(x.den); }

}  // namespace erp::tb
