#include "ray_stepper.h"

namespace erp::hw {

void ray_stepper(const AxisRegisters& regs, int slices, hls::stream<AxisPosition>& positions) {
  // clang-format off
#pragma HLS INTERFACE mode=axis port=positions
#pragma HLS INTERFACE mode=s_axilite port=regs
#pragma HLS INTERFACE mode=s_axilite port=slices
#pragma HLS INTERFACE mode=s_axilite port=return
  // clang-format on
  // The trip counts bound kMaxSliceSide slices and windows of at most 2 N rays an axis.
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
