#include "sampler.h"

namespace erp::hw {

void sampler(hls::stream<std::uint16_t>& voxels, int nx, int ny,
             hls::stream<SamplerRequest>& requests, hls::stream<std::uint16_t>& samples,
             int count) {
  // clang-format off
#pragma HLS INTERFACE mode=axis port=voxels
#pragma HLS INTERFACE mode=axis port=requests
#pragma HLS INTERFACE mode=axis port=samples
#pragma HLS INTERFACE mode=ap_none port=nx
#pragma HLS INTERFACE mode=ap_none port=ny
#pragma HLS INTERFACE mode=ap_none port=count
#pragma HLS INTERFACE mode=ap_ctrl_hs port=return
  // clang-format on
  // The trip counts bound a slice of kMaxSliceSide^2 voxels and its at most 4 N^2 samples.
  static std::uint16_t bank[4][kBankWords];
#pragma HLS ARRAY_PARTITION variable = bank dim = 1 complete
  const Formats& f = kDefaultFormats;
  // Every bank is indexed by a constant (the unrolled loops over b), as the RTL routes them: a
  // load writes the one bank its parity names, a request reads all four in the same cycle and
  // then routes them to the footprint's corners by the footprint's parity. So no access has a
  // runtime bank index, and the schedule can prove II = 1.
load_rows:
  for (int y = 0; y < ny; ++y) {
#pragma HLS LOOP_TRIPCOUNT min = 2 max = 256
  load_voxels:
    for (int x = 0; x < nx; ++x) {
#pragma HLS LOOP_TRIPCOUNT min = 2 max = 256
#pragma HLS PIPELINE II = 1
      const std::uint16_t v = voxels.read();
    load_bank:
      for (int b = 0; b < 4; ++b) {
#pragma HLS UNROLL
        if (b == bank_of(x, y)) bank[b][bank_address(x, y)] = v;
      }
    }
  }
sample_rays:
  for (int i = 0; i < count; ++i) {
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 262144
#pragma HLS PIPELINE II = 1
    const SamplerRequest r = requests.read();
    const AxisTap tx = axis_tap(r.x_weighted, nx, f);
    const AxisTap ty = axis_tap(r.y_weighted, ny, f);
    // Bank b = (y parity, x parity) holds the footprint voxel of that parity.
    std::uint16_t read[4];
  read_banks:
    for (int b = 0; b < 4; ++b) {
#pragma HLS UNROLL
      const int x = tx.index + ((tx.index ^ b) & 1), y = ty.index + ((ty.index ^ (b >> 1)) & 1);
      read[b] = bank[b][bank_address(x, y)];
    }
    const int corner = bank_of(tx.index, ty.index);  // the bank of voxel (0, 0)
    samples.write(
        static_cast<std::uint16_t>(sample_voxels(read[corner], read[corner ^ 1], read[corner ^ 2],
                                                 read[corner ^ 3], tx.weight, ty.weight, f)));
  }
}

}  // namespace erp::hw
