#include "combine_unit.h"

namespace erp::hw {

void combine_unit(std::int32_t src_x_first, std::int32_t src_x_count, std::int32_t src_y_first,
                  std::int32_t src_y_count, std::int32_t dst_x_first, std::int32_t dst_x_count,
                  std::int32_t dst_y_first, std::int32_t dst_y_count, std::int32_t shift_x,
                  std::int32_t shift_y, hls::stream<Rgba16>& behind, hls::stream<Rgba16>& front,
                  hls::stream<Rgba16>& combined) {
  // clang-format off
#pragma HLS INTERFACE mode=ap_none port=src_x_first
#pragma HLS INTERFACE mode=ap_none port=src_x_count
#pragma HLS INTERFACE mode=ap_none port=src_y_first
#pragma HLS INTERFACE mode=ap_none port=src_y_count
#pragma HLS INTERFACE mode=ap_none port=dst_x_first
#pragma HLS INTERFACE mode=ap_none port=dst_x_count
#pragma HLS INTERFACE mode=ap_none port=dst_y_first
#pragma HLS INTERFACE mode=ap_none port=dst_y_count
#pragma HLS INTERFACE mode=ap_none port=shift_x
#pragma HLS INTERFACE mode=ap_none port=shift_y
#pragma HLS INTERFACE mode=axis port=behind
#pragma HLS INTERFACE mode=axis port=front
#pragma HLS INTERFACE mode=axis port=combined
#pragma HLS INTERFACE mode=ap_ctrl_hs port=return
#pragma HLS DATAFLOW
  // clang-format on
  hls::stream<Rgba16> merged("merged");
#pragma HLS STREAM variable = merged depth = 4
  merge_unit(src_x_first, src_x_count, src_y_first, src_y_count, dst_x_first, dst_x_count,
             dst_y_first, dst_y_count, shift_x, shift_y, behind, merged);
  const int rays = dst_x_count * dst_y_count;
  // The trip count bounds a window of at most 4 N^2 rays for N = kMaxSliceSide.
combine_rays:
  for (int k = 0; k < rays; ++k) {
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 262144
#pragma HLS PIPELINE II = 1
    const Rgba16 part = front.read();
    combined.write(composite_b2f(merged.read(), part, kDefaultFormats));
  }
}

}  // namespace erp::hw
