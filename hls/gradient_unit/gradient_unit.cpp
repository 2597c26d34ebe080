#include "gradient_unit.h"

namespace erp::hw {

void gradient_unit(hls::stream<GradientNeighbours>& neighbours,
                   hls::stream<VoxelGradient>& gradients) {
  // clang-format off
#pragma HLS INTERFACE mode=axis port=neighbours
#pragma HLS INTERFACE mode=axis port=gradients
#pragma HLS INTERFACE mode=ap_ctrl_none port=return
#pragma HLS PIPELINE II = 1
  // clang-format on
  gradients.write(central_differences(neighbours.read()));
}

}  // namespace erp::hw
