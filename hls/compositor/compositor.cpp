#include "compositor.h"

namespace erp::hw {

void compositor(hls::stream<CompositorBeat>& beats, hls::stream<Rgba16>& rays, int count) {
  // clang-format off
#pragma HLS INTERFACE mode=axis port=beats
#pragma HLS INTERFACE mode=axis port=rays
#pragma HLS INTERFACE mode=s_axilite port=count
#pragma HLS INTERFACE mode=s_axilite port=return
  // clang-format on
composite_rays:
  for (int i = 0; i < count; ++i) {
#pragma HLS PIPELINE II = 1
    const CompositorBeat b = beats.read();
    rays.write(composite_b2f(b.partial, b.sample, kDefaultFormats));
  }
}

}  // namespace erp::hw
