#include "split_unit.h"

namespace erp::hw {
namespace {

int floor_half(int v) { return v >= 0 ? v / 2 : -((1 - v) / 2); }

}  // namespace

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
  // Split ray k of an axis continues parent (k + shift) / 2, or averages the two around it:
  // parents floor(t / 2) and ceil(t / 2) for t = first + k + shift. The parent grid spans
  // [q0, q1] across and [p0, p1] down; the walk covers its union with the source window.
  static Rgba16 line[2][kMaxSplitLine];  // source rows by parity, grid columns
#pragma HLS ARRAY_PARTITION variable = line complete dim = 1
  const int tx0 = dst_x_first + shift_x, ty0 = dst_y_first + shift_y;
  const int ty1 = ty0 + dst_y_count - 1, tx1 = tx0 + dst_x_count - 1;
  const int q0 = floor_half(tx0), q1 = floor_half(tx1) + (tx1 & 1);
  const int p0 = floor_half(ty0), p1 = floor_half(ty1) + (ty1 & 1);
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
    // The split rows whose lower parent row is p: t = 2p - 1 (parents p - 1, p) and t = 2p.
  split_rows:
    for (int t = 2 * p - 1; t <= 2 * p; ++t) {
      if (t < ty0 || t > ty1) continue;
      const int upper = floor_half(t), lower = upper + (t & 1);
    split_rays:
      for (int kx = 0; kx < dst_x_count; ++kx) {
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 2048
#pragma HLS PIPELINE II = 1
        const int tx = tx0 + kx, left = floor_half(tx) - q0, right = left + (tx & 1);
        SplitWindow w;
        w.tap[0] = line[upper & 1][left];
        w.tap[1] = line[upper & 1][right];
        w.tap[2] = line[lower & 1][left];
        w.tap[3] = line[lower & 1][right];
        split.write(split_filter(w, kDefaultFormats));
      }
    }
  }
}

}  // namespace erp::hw
