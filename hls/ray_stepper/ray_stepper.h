#pragma once
// Ray stepper: each ray's position on each slice of a region, by incremental fixed-point
// addition from per-region plan registers. Positions are separable (x depends on the ray's
// column only, y on its row), so one axis stepper per axis serves the whole window.

#include <cstdint>

#include "erp/formats.h"
#include "hls_stream.h"

namespace erp::hw {

// One axis of one region, every value in Q(position_frac_bits): the position of the window's
// first ray and the spacing between rays on the region's first processed slice, and how much
// each changes per slice in processing order.
struct AxisRegisters {
  std::int64_t first_position = 0;
  std::int64_t first_spacing = 0;
  std::int64_t position_step = 0;
  std::int64_t spacing_step = 0;
  std::int32_t rays = 0;    // window width along this axis
  std::int32_t voxels = 0;  // volume size along this axis: in-volume test bound
};

// A ray's position rounded to the sampler's weight grid: voxel = weighted >> weight_bits.
struct AxisPosition {
  std::int32_t weighted = 0;  // position in units of 2^-weight_bits voxel
  bool in_volume = false;     // 0 <= position <= voxels - 1
};

// The stepper's running state for one axis: advanced once per slice.
struct AxisStepper {
  std::int64_t first_position = 0;
  std::int64_t spacing = 0;

  explicit AxisStepper(const AxisRegisters& r)
      : first_position(r.first_position), spacing(r.first_spacing) {}
  void next_slice(const AxisRegisters& r) {
    first_position += r.position_step;
    spacing += r.spacing_step;
  }
};

inline AxisPosition round_to_weights(std::int64_t position, int voxels, const Formats& f) {
  const int shift = f.position_frac_bits - f.weight_bits;
  const std::int64_t w = (position + (std::int64_t{1} << (shift - 1))) >> shift;
  const std::int64_t last = static_cast<std::int64_t>(voxels - 1) << f.weight_bits;
  // Rays far outside the volume only need to stay outside: clamp to a 32-bit port.
  const std::int64_t limit = std::int64_t{1} << 30;
  AxisPosition p;
  p.in_volume = w >= 0 && w <= last;
  p.weighted = static_cast<std::int32_t>(w < -limit ? -limit : (w > limit ? limit : w));
  return p;
}

// All rays of the current slice along one axis: out[k] for k in [0, regs.rays).
inline void step_axis(const AxisRegisters& regs, const AxisStepper& state, const Formats& f,
                      AxisPosition* out) {
  std::int64_t position = state.first_position;
step_rays:
  for (int k = 0; k < regs.rays; ++k) {
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 512
#pragma HLS PIPELINE II = 1
    out[k] = round_to_weights(position, regs.voxels, f);
    position += state.spacing;
  }
}

// Vitis top: streams the positions of every ray of `slices` slices of one axis. The registers
// are the RTL's plain ports, one per AxisRegisters field, started by ap_ctrl_hs.
void ray_stepper(std::int64_t first_position, std::int64_t first_spacing,
                 std::int64_t position_step, std::int64_t spacing_step, int rays, int voxels,
                 int slices, hls::stream<AxisPosition>& positions);

}  // namespace erp::hw
