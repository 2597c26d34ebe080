#include "merge_unit.h"

namespace erp::hw {

void merge_unit(std::int32_t src_x_first, std::int32_t src_x_count, std::int32_t src_y_first,
                std::int32_t src_y_count, std::int32_t dst_x_first, std::int32_t dst_x_count,
                std::int32_t dst_y_first, std::int32_t dst_y_count, std::int32_t shift_x,
                std::int32_t shift_y, hls::stream<Rgba16>& source, hls::stream<Rgba16>& merged) {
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
#pragma HLS INTERFACE mode=axis port=source
#pragma HLS INTERFACE mode=axis port=merged
#pragma HLS INTERFACE mode=ap_ctrl_hs port=return
  // clang-format on
  // The grid: every source ray a merged window touches, from one left of the first window
  // centre (2 * first - shift) to one right of the last, along each axis. The loops walk the
  // union of the grid and the source window, so every source ray is consumed in order.
  static Rgba16 line_above[kMaxMergeLine], line_middle[kMaxMergeLine];  // grid rows v-2, v-1
  Rgba16 window[3][3];
#pragma HLS ARRAY_PARTITION variable = window complete dim = 0
  const int u0 = 2 * dst_x_first - shift_x - 1, u1 = u0 + 2 * dst_x_count;
  const int v0 = 2 * dst_y_first - shift_y - 1, v1 = v0 + 2 * dst_y_count;
  const int sx1 = src_x_first + src_x_count - 1, sy1 = src_y_first + src_y_count - 1;
  const int u_begin = u0 < src_x_first ? u0 : src_x_first, u_end = u1 > sx1 ? u1 : sx1;
  const int v_begin = v0 < src_y_first ? v0 : src_y_first, v_end = v1 > sy1 ? v1 : sy1;
  // The trip counts bound windows of at most kMaxMergeLine rays a row.
merge_rows:
  for (int v = v_begin; v <= v_end; ++v) {
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 2048
  merge_columns:
    for (int u = u_begin; u <= u_end; ++u) {
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 2048
#pragma HLS PIPELINE II = 1
      const bool in_source = u >= src_x_first && u <= sx1 && v >= src_y_first && v <= sy1;
      const Rgba16 value = in_source ? source.read() : Rgba16{};
      if (u < u0 || u > u1 || v < v0 || v > v1) continue;
      const int gu = u - u0, gv = v - v0;
      const Rgba16 column[3] = {line_above[gu], line_middle[gu], value};
      line_above[gu] = line_middle[gu];
      line_middle[gu] = value;
    shift_window:
      for (int r = 0; r < 3; ++r) {
        window[r][0] = window[r][1];
        window[r][1] = window[r][2];
        window[r][2] = column[r];
      }
      // A window centre sits on every other grid column and row, from the second.
      if (gu >= 2 && gv >= 2 && gu % 2 == 0 && gv % 2 == 0) {
        MergeWindow w;
        for (int t = 0; t < 9; ++t) w.tap[t] = window[t / 3][t % 3];
        merged.write(bartlett_filter(w, kDefaultFormats));
      }
    }
  }
}

}  // namespace erp::hw
