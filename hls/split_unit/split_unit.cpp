#include "split_unit.h"

namespace erp::hw {

void split_unit(std::int32_t src_x_first, std::int32_t src_x_count, std::int32_t src_y_first,
                std::int32_t src_y_count, std::int32_t dst_x_first, std::int32_t dst_x_count,
                std::int32_t dst_y_first, std::int32_t dst_y_count, std::int32_t shift_x,
                std::int32_t shift_y, hls::stream<Rgba16>& source, hls::stream<Rgba16>& split) {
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
#pragma HLS INTERFACE mode=axis port=split
#pragma HLS INTERFACE mode=ap_ctrl_hs port=return
  // clang-format on
  // Split ray k of an axis has the parents split_parents() names. The parent grid spans
  // [q0, q1] across and [p0, p1] down; the walk covers its union with the source window.
  static Rgba16 line[2][kMaxSplitLine];  // source rows by parity, grid columns
#pragma HLS ARRAY_PARTITION variable = line complete dim = 1
  int first_x[2], last_x[2], first_y[2], last_y[2];
  split_parents(dst_x_first, shift_x, first_x);
  split_parents(dst_x_first + dst_x_count - 1, shift_x, last_x);
  split_parents(dst_y_first, shift_y, first_y);
  split_parents(dst_y_first + dst_y_count - 1, shift_y, last_y);
  const int q0 = first_x[0], q1 = last_x[1], p0 = first_y[0], p1 = last_y[1];
  const int sx1 = src_x_first + src_x_count - 1, sy1 = src_y_first + src_y_count - 1;
  const int u_begin = q0 < src_x_first ? q0 : src_x_first, u_end = q1 > sx1 ? q1 : sx1;
  const int p_begin = p0 < src_y_first ? p0 : src_y_first, p_end = p1 > sy1 ? p1 : sy1;
  // The trip counts bound windows of at most kMaxSplitLine parents a row.
split_source_rows:
  for (int p = p_begin; p <= p_end; ++p) {
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 2048
  split_load:
    for (int u = u_begin; u <= u_end; ++u) {
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 2048
#pragma HLS PIPELINE II = 1
      const bool in_source = u >= src_x_first && u <= sx1 && p >= src_y_first && p <= sy1;
      const Rgba16 value = in_source ? source.read() : Rgba16{};
      if (u >= q0 && u <= q1) line[p & 1][u - q0] = value;
    }
    // The split rows whose lower parent row is p: t = ky + first + shift = 2p - 1 (parents
    // p - 1 and p) and 2p (parent p twice).
  split_rows:
    for (int t = 2 * p - 1; t <= 2 * p; ++t) {
      const int ky = t - shift_y - dst_y_first;
      if (ky < 0 || ky >= dst_y_count) continue;
      int py[2];
      split_parents(dst_y_first + ky, shift_y, py);
    split_rays:
      for (int kx = 0; kx < dst_x_count; ++kx) {
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 2048
#pragma HLS PIPELINE II = 1
        int px[2];
        split_parents(dst_x_first + kx, shift_x, px);
        SplitWindow w;
        w.tap[0] = line[py[0] & 1][px[0] - q0];
        w.tap[1] = line[py[0] & 1][px[1] - q0];
        w.tap[2] = line[py[1] & 1][px[0] - q0];
        w.tap[3] = line[py[1] & 1][px[1] - q0];
        split.write(split_filter(w, kDefaultFormats));
      }
    }
  }
}

}  // namespace erp::hw
