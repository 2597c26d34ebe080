#include "shader.h"

namespace erp::hw {

void shader(const ShaderTables& tables, const ShaderRegisters& regs,
            hls::stream<ShaderRequest>& requests, hls::stream<Rgba16>& colours, int count) {
  // clang-format off
#pragma HLS INTERFACE mode=axis port=requests
#pragma HLS INTERFACE mode=axis port=colours
#pragma HLS INTERFACE mode=bram port=tables
#pragma HLS INTERFACE mode=s_axilite port=regs
#pragma HLS INTERFACE mode=s_axilite port=count
#pragma HLS INTERFACE mode=s_axilite port=return
  // clang-format on
  // The trip count bounds ER: at most 4 N^2 samples a slice for N = kMaxSliceSide.
shade_samples:
  for (int i = 0; i < count; ++i) {
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 262144
#pragma HLS PIPELINE II = 1
    const ShaderRequest r = requests.read();
    colours.write(shade_sample(r.sample, r.gradient, tables, regs, kDefaultFormats));
  }
}

}  // namespace erp::hw
