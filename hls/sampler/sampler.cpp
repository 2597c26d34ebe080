#include "sampler.h"

namespace erp::hw {

void sampler(const std::uint16_t slice[kMaxSliceVoxels], int nx, int ny,
             hls::stream<SamplerRequest>& requests, hls::stream<std::uint16_t>& samples,
             int count) {
  // clang-format off
#pragma HLS INTERFACE mode=axis port=requests
#pragma HLS INTERFACE mode=axis port=samples
#pragma HLS INTERFACE mode=m_axi port=slice offset=slave bundle=gmem
#pragma HLS INTERFACE mode=s_axilite port=nx
#pragma HLS INTERFACE mode=s_axilite port=ny
#pragma HLS INTERFACE mode=s_axilite port=count
#pragma HLS INTERFACE mode=s_axilite port=return
  // clang-format on
  const Formats& f = kDefaultFormats;
sample_rays:
  for (int i = 0; i < count; ++i) {
#pragma HLS PIPELINE II = 1
    const SamplerRequest r = requests.read();
    const AxisTap tx = axis_tap(r.x_weighted, nx, f);
    const AxisTap ty = axis_tap(r.y_weighted, ny, f);
    const int row = ty.index * nx + tx.index;
    samples.write(
        static_cast<std::uint16_t>(sample_voxels(slice[row], slice[row + 1], slice[row + nx],
                                                 slice[row + nx + 1], tx.weight, ty.weight, f)));
  }
}

}  // namespace erp::hw
