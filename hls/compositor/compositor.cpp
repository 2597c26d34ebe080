#include "compositor.h"

namespace erp::hw {

void compositor(hls::stream<CompositorBeat>& beats, hls::stream<Rgba16>& rays) {
  // clang-format off
#pragma HLS INTERFACE mode=axis port=beats
#pragma HLS INTERFACE mode=axis port=rays
#pragma HLS INTERFACE mode=ap_ctrl_none port=return
#pragma HLS PIPELINE II = 1
  // clang-format on
  const CompositorBeat b = beats.read();
  rays.write(composite_b2f(b.partial, b.sample, kDefaultFormats));
}

}  // namespace erp::hw
