#include "ray_stepper.h"

namespace erp::hw {

void ray_stepper(std::int64_t first_position, std::int64_t first_spacing,
                 std::int64_t position_step, std::int64_t spacing_step, int rays, int voxels,
                 int slices, hls::stream<AxisPosition>& positions) {
  // clang-format off
#pragma HLS INTERFACE mode=axis port=positions
#pragma HLS INTERFACE mode=ap_none port=first_position
#pragma HLS INTERFACE mode=ap_none port=first_spacing
#pragma HLS INTERFACE mode=ap_none port=position_step
#pragma HLS INTERFACE mode=ap_none port=spacing_step
#pragma HLS INTERFACE mode=ap_none port=rays
#pragma HLS INTERFACE mode=ap_none port=voxels
#pragma HLS INTERFACE mode=ap_none port=slices
#pragma HLS INTERFACE mode=ap_ctrl_hs port=return
  // clang-format on
  // The trip counts bound kMaxSliceSide slices and windows of at most 2 N rays an axis.
  AxisRegisters regs;
  regs.first_position = first_position, regs.first_spacing = first_spacing;
  regs.position_step = position_step, regs.spacing_step = spacing_step;
  regs.rays = rays, regs.voxels = voxels;
  AxisStepper state(regs);
step_slices:
  for (int s = 0; s < slices; ++s) {
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 256
    std::int64_t position = state.first_position;
  step_rays:
    for (int k = 0; k < regs.rays; ++k) {
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 512
#pragma HLS PIPELINE II = 1
      positions.write(round_to_weights(position, regs.voxels, kDefaultFormats));
      position += state.spacing;
    }
    state.next_slice(regs);
  }
}

}  // namespace erp::hw
