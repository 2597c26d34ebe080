#include "sample_gate.h"

namespace erp::hw {

void sample_gate(bool front_to_back, std::uint32_t termination_opacity,
                 hls::stream<GateBeat>& beats, hls::stream<GatedColour>& colours) {
  // clang-format off
#pragma HLS INTERFACE mode=ap_none port=front_to_back
#pragma HLS INTERFACE mode=ap_none port=termination_opacity
#pragma HLS INTERFACE mode=axis port=beats
#pragma HLS INTERFACE mode=axis port=colours
#pragma HLS INTERFACE mode=ap_ctrl_none port=return
#pragma HLS PIPELINE II = 1
  // clang-format on
  const GateBeat b = beats.read();
  colours.write({b.colour, sample_kept(b, front_to_back, termination_opacity, kDefaultFormats)});
}

}  // namespace erp::hw
