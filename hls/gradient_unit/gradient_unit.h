#pragma once
// Gradient unit: the central differences of one voxel. Its six neighbours come in from the
// column banks (the x neighbours over the ring from the PEs either side) with a border flag per
// axis; the three components leave as exact integers, which the sampler then interpolates at
// the ray's position with the bilinear weights of the sample itself.

#include <cstdint>

#include "erp/formats.h"
#include "hls_stream.h"

namespace erp::hw {

// One gradient component at a voxel: the central difference times two, or at a border the
// one-sided difference times two, so every gradient of voxel_bits data is an exact integer.
// `before` and `after` are the neighbours (the voxel itself at a border).
inline std::int32_t gradient_component(std::int32_t before, std::int32_t after, bool border) {
  return (border ? 2 : 1) * (after - before);
}

// A voxel's neighbourhood along x, y and z, in that order.
struct GradientNeighbours {
  std::uint16_t before[3] = {0, 0, 0}, after[3] = {0, 0, 0};
  bool border[3] = {false, false, false};
};

struct VoxelGradient {
  std::int32_t g[3] = {0, 0, 0};
};

inline VoxelGradient central_differences(const GradientNeighbours& n) {
  VoxelGradient out;
  for (int a = 0; a < 3; ++a) out.g[a] = gradient_component(n.before[a], n.after[a], n.border[a]);
  return out;
}

// Vitis top, free-running (ap_ctrl_none) as its RTL: one gradient per neighbourhood, each
// call one beat.
void gradient_unit(hls::stream<GradientNeighbours>& neighbours,
                   hls::stream<VoxelGradient>& gradients);

}  // namespace erp::hw
