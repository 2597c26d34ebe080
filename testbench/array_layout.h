#pragma once
// The RTL array's host-side layout, for the bench and the co-simulation that drive it: the
// region registers as the ray issuer takes them, a ray's buffer address in the six memories of
// a PE's bank (ray_bank.sv), and per-PE fields of the array's packed ports.

#include <array>
#include <cstdint>

#include "hls/golden/golden.h"
#include "testbench/axis_words.h"
#include "tlm/register_map.h"

namespace erp::rtl {

// The PE that owns a window column (ray_issuer.sv): its footprint's base voxel column, inside
// the volume clamped to nx - 2, mod P; outside the volume the interleave simply continues.
inline int column_owner(const hw::AxisPosition& x, int nx, int pes, int weight_bits) {
  int base = x.weighted >> weight_bits;
  if (x.in_volume && base > nx - 2) base = nx - 2;
  return ((base % pes) + pes) % pes;
}

constexpr int ceil_log2(long long n) { return n <= 1 ? 0 : 1 + ceil_log2((n + 1) / 2); }

// A window's address bits in one of a bank's memories (pe.sv's SA): a sixth of the window, and
// up to a column and a row more.
constexpr int bank_memory_bits(int max_rays, int max_window) {
  return ceil_log2((max_rays + 5) / 6 + max_window);
}

// Ray (kx, ky) of a window `columns` wide in the bank's half `half`: the half, the row's
// parity, the column mod 3, then (ky >> 1) * ceil(columns / 3) + kx / 3 in `memory_bits`.
inline Words buffer_address(int memory_bits, int half, int kx, int ky, int columns) {
  const std::uint64_t thirds = static_cast<std::uint64_t>(columns + 2) / 3;
  const std::uint64_t a =
      std::uint64_t(half) << (memory_bits + 3) | std::uint64_t(ky & 1) << (memory_bits + 2) |
      std::uint64_t(kx % 3) << memory_bits |
      (static_cast<std::uint64_t>(ky >> 1) * thirds + static_cast<std::uint64_t>(kx / 3));
  return {static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(a >> 32)};
}

// The buffer banks' host port is registered both ways (the address in pe_array.sv, the word in
// pe.sv), and a bank reads a clock after its address: a word comes out this many clocks after
// its address goes in.
constexpr int kBufferReadClocks = 3;

// A region's registers in field order (tlm/register_map.h).
using tlm_model::kRegionFields;
inline std::array<std::int64_t, kRegionFields> region_fields(const hw::RegionRegisters& r,
                                                             int slices) {
  return {slices,
          r.x.count,
          r.y.count,
          r.step_x.first_position,
          r.step_x.first_spacing,
          r.step_x.position_step,
          r.step_x.spacing_step,
          r.step_y.first_position,
          r.step_y.first_spacing,
          r.step_y.position_step,
          r.step_y.spacing_step,
          r.x.first,
          r.y.first,
          r.shift_x,
          r.shift_y};
}

// Bits [at, at + width) of a packed port image.
inline void put_bits(Words& port, int at, const Words& value, int width) {
  for (int b = 0; b < width; ++b) {
    const bool bit = (value[static_cast<std::size_t>(b / 32)] >> (b % 32)) & 1u;
    const int i = at + b;
    auto& word = port[static_cast<std::size_t>(i / 32)];
    word = bit ? word | (1u << (i % 32)) : word & ~(1u << (i % 32));
  }
}
inline Words get_bits(const Words& port, int at, int width) {
  Words value(static_cast<std::size_t>((width + 31) / 32), 0);
  for (int b = 0; b < width; ++b) {
    const int i = at + b;
    if ((port[static_cast<std::size_t>(i / 32)] >> (i % 32)) & 1u) {
      value[static_cast<std::size_t>(b / 32)] |= 1u << (b % 32);
    }
  }
  return value;
}
constexpr std::size_t words_of(int bits) { return static_cast<std::size_t>((bits + 31) / 32); }

}  // namespace erp::rtl
