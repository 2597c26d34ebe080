// constant_divider.sv against C++'s / and % for every 16-bit value and every divisor from 1 to
// 24: the quotient and remainder must match bit for bit.
#include <cstdint>
#include <cstdio>

#include "Vconstant_divider_top.h"

namespace {

constexpr int kWidth = 16;
constexpr int kDivisors = 24;

// Bits [low, low + count) of a Verilator wide port.
template <typename Wide>
std::uint32_t field(const Wide& words, int low, int count) {
  std::uint32_t v = 0;
  for (int i = 0; i < count; ++i) {
    const int bit = low + i;
    v |= ((words[bit / 32] >> (bit % 32)) & 1u) << i;
  }
  return v;
}

}  // namespace

int main() {
  Vconstant_divider_top model;
  long mismatches = 0;
  for (std::uint32_t value = 0; value < (1u << kWidth); ++value) {
    model.value = value;
    model.eval();
    for (int d = 1; d <= kDivisors; ++d) {
      const std::uint32_t quotient = field(model.quotients, (d - 1) * kWidth, kWidth);
      const std::uint32_t remainder = field(model.remainders, (d - 1) * 8, 8);
      if (quotient != value / d || remainder != value % d) {
        if (mismatches++ < 5) {
          std::fprintf(stderr, "constant_divider: %u / %d gave %u rem %u, not %u rem %u\n", value,
                       d, quotient, remainder, value / d, value % d);
        }
      }
    }
  }
  model.final();
  if (mismatches != 0) {
    std::fprintf(stderr, "constant_divider: %ld mismatches\n", mismatches);
    return 1;
  }
  std::printf("constant_divider: %d values x %d divisors, quotient and remainder exact\n",
              1 << kWidth, kDivisors);
  return 0;
}
