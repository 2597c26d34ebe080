#include "sampler.h"

namespace erp::hw {

void sampler(hls::stream<std::uint16_t>& voxels, int nx, int ny,
             hls::stream<SamplerRequest>& requests, hls::stream<std::uint16_t>& samples,
             int count) {
  // clang-format off
#pragma HLS INTERFACE mode=axis port=voxels
#pragma HLS INTERFACE mode=axis port=requests
#pragma HLS INTERFACE mode=axis port=samples
#pragma HLS INTERFACE mode=s_axilite port=nx
#pragma HLS INTERFACE mode=s_axilite port=ny
#pragma HLS INTERFACE mode=s_axilite port=count
#pragma HLS INTERFACE mode=s_axilite port=return
  // clang-format on
  static std::uint16_t bank[4][kBankWords];
#pragma HLS ARRAY_PARTITION variable = bank dim = 1 complete
  const Formats& f = kDefaultFormats;
load_rows:
  for (int y = 0; y < ny; ++y) {
  load_voxels:
    for (int x = 0; x < nx; ++x) {
#pragma HLS PIPELINE II = 1
      bank[bank_of(x, y)][bank_address(x, y)] = voxels.read();
    }
  }
sample_rays:
  for (int i = 0; i < count; ++i) {
#pragma HLS PIPELINE II = 1
    const SamplerRequest r = requests.read();
    const AxisTap tx = axis_tap(r.x_weighted, nx, f);
    const AxisTap ty = axis_tap(r.y_weighted, ny, f);
    auto voxel = [&](int dx, int dy) {
      const int x = tx.index + dx, y = ty.index + dy;
      return bank[bank_of(x, y)][bank_address(x, y)];
    };
    samples.write(static_cast<std::uint16_t>(sample_voxels(voxel(0, 0), voxel(1, 0), voxel(0, 1),
                                                           voxel(1, 1), tx.weight, ty.weight, f)));
  }
}

}  // namespace erp::hw
