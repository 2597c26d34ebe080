#include "compositor.h"

namespace erp::hw {

void compositor(hls::stream<CompositorBeat>& beats, hls::stream<Rgba16>& rays, int count) {
  // clang-format off
#pragma HLS INTERFACE mode=axis port=beats
#pragma HLS INTERFACE mode=axis port=rays
#pragma HLS INTERFACE mode=s_axilite port=count
#pragma HLS INTERFACE mode=s_axilite port=return
  // clang-format on
  // The trip count bounds ER: at most 4 N^2 samples a slice for N = kMaxSliceSide.
composite_rays:
  for (int i = 0; i < count; ++i) {
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 262144
#pragma HLS PIPELINE II = 1
    const CompositorBeat b = beats.read();
    rays.write(composite_b2f(b.partial, b.sample, kDefaultFormats));
  }
}

}  // namespace erp::hw
