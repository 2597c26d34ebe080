#pragma once
// Sampler: bilinear interpolation of one slice at a ray's position, reading the four voxels a
// two-row slice buffer holds. Also interpolates the gradient slice with the same weights.

#include <cstdint>

#include "erp/formats.h"
#include "erp_fixed.h"
#include "hls_stream.h"

namespace erp::hw {

// Lower voxel index and weight of one axis: the position is voxel + weight / 2^weight_bits,
// weight in [0, 2^weight_bits]; the last voxel interpolates from its left neighbour at full
// weight, so index + 1 is always inside the slice.
struct AxisTap {
  std::int32_t index = 0;
  std::int32_t weight = 0;
};

inline AxisTap axis_tap(std::int32_t weighted, int voxels, const Formats& f) {
  AxisTap t;
  t.index = weighted >> f.weight_bits;
  t.weight = weighted & ((1 << f.weight_bits) - 1);
  if (t.index >= voxels - 1) {
    t.index = voxels - 2;
    t.weight = 1 << f.weight_bits;
  }
  return t;
}

// sum_ij v_ij w_i w_j with weights in 2^-weight_bits, kept exact (2*weight_bits more bits).
inline std::int64_t bilinear_exact(std::int64_t v00, std::int64_t v10, std::int64_t v01,
                                   std::int64_t v11, std::int32_t wx, std::int32_t wy,
                                   const Formats& f) {
  const std::int64_t one = std::int64_t{1} << f.weight_bits;
  const std::int64_t top = v00 * (one - wx) + v10 * wx;
  const std::int64_t bottom = v01 * (one - wx) + v11 * wx;
  return top * (one - wy) + bottom * wy;
}

// The interpolated intensity, rounded back to voxel_bits.
inline std::uint32_t sample_voxels(std::uint32_t v00, std::uint32_t v10, std::uint32_t v01,
                                   std::uint32_t v11, std::int32_t wx, std::int32_t wy,
                                   const Formats& f) {
  return static_cast<std::uint32_t>(
      round_shift(bilinear_exact(v00, v10, v01, v11, wx, wy, f), 2 * f.weight_bits));
}

// An interpolated gradient component with gradient_frac_bits of fraction.
inline std::int32_t sample_gradient(std::int32_t g00, std::int32_t g10, std::int32_t g01,
                                    std::int32_t g11, std::int32_t wx, std::int32_t wy,
                                    const Formats& f) {
  return static_cast<std::int32_t>(round_shift(bilinear_exact(g00, g10, g01, g11, wx, wy, f),
                                               2 * f.weight_bits - f.gradient_frac_bits));
}

struct SamplerRequest {
  std::int32_t x_weighted = 0, y_weighted = 0;  // from the ray stepper
};

// The slice buffer: four banks by (y parity, x parity), so the four voxels of any bilinear
// footprint come from four different single-port memories in one cycle.
constexpr int kMaxSliceSide = 256;
constexpr int kBankWords = (kMaxSliceSide / 2) * (kMaxSliceSide / 2);

inline int bank_of(int x, int y) { return ((y & 1) << 1) | (x & 1); }
inline int bank_address(int x, int y) { return (y >> 1) * (kMaxSliceSide / 2) + (x >> 1); }

// Vitis top: loads one slice of nx * ny voxels (row by row, nx, ny <= kMaxSliceSide) into the
// banked slice buffer, then answers `count` requests with one sample each. Ports as the RTL's
// (tests/check_interfaces.py): the scalars are plain wires, started by ap_ctrl_hs.
void sampler(hls::stream<std::uint16_t>& voxels, int nx, int ny,
             hls::stream<SamplerRequest>& requests, hls::stream<std::uint16_t>& samples, int count);

}  // namespace erp::hw
