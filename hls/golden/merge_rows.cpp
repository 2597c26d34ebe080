#include "merge_rows.h"

#include <algorithm>
#include <vector>

namespace erp::hw {
namespace {

// One source row filtered along x at every destination column: l + 2c + r per channel, with
// rays outside the source window empty. Four channels of a ray side by side.
struct FilteredRow {
  std::vector<std::uint64_t> sums;  // 4 per destination column
  int source_row = 0;               // the lattice row it was filtered from
};

int ceil_half(int v) { return -floor_half(-v); }

void filter_row(const Rgba16* src, WindowAxis src_x, WindowAxis src_y, int shift_x,
                WindowAxis dst_x, int lattice_row, FilteredRow& out) {
  out.sums.assign(static_cast<std::size_t>(dst_x.count) * 4, 0);
  out.source_row = lattice_row;
  const int iy = lattice_row - src_y.first;
  if (iy < 0 || iy >= src_y.count) return;
  const Rgba16* row = src + static_cast<std::size_t>(iy) * src_x.count;
  // Local index of destination column jx's centre tap: 2 jx + centre0.
  const int centre0 = 2 * dst_x.first - shift_x - src_x.first;
  // Columns whose three taps all lie in the window: 1 <= 2 jx + centre0 <= count - 2.
  const int inner_lo = std::clamp(ceil_half(1 - centre0), 0, dst_x.count);
  const int inner_hi = std::clamp(floor_half(src_x.count - 2 - centre0) + 1, inner_lo, dst_x.count);
  std::uint64_t* sum = out.sums.data();
  auto edge = [&](int jx) {
    const int c = 2 * jx + centre0;
    for (int d = -1; d <= 1; ++d) {
      if (c + d < 0 || c + d >= src_x.count) continue;
      const Rgba16* ray = &row[c + d];
      const std::uint64_t w = d == 0 ? 2 : 1;
      std::uint64_t* s = sum + 4 * jx;
      s[0] += w * ray->r, s[1] += w * ray->g, s[2] += w * ray->b, s[3] += w * ray->a;
    }
  };
  for (int jx = 0; jx < inner_lo; ++jx) edge(jx);
  for (int jx = inner_lo; jx < inner_hi; ++jx) {
    const Rgba16* c = &row[2 * jx + centre0];
    std::uint64_t* s = sum + 4 * jx;
    s[0] = std::uint64_t{c[-1].r} + 2 * std::uint64_t{c[0].r} + c[1].r;
    s[1] = std::uint64_t{c[-1].g} + 2 * std::uint64_t{c[0].g} + c[1].g;
    s[2] = std::uint64_t{c[-1].b} + 2 * std::uint64_t{c[0].b} + c[1].b;
    s[3] = std::uint64_t{c[-1].a} + 2 * std::uint64_t{c[0].a} + c[1].a;
  }
  for (int jx = inner_hi; jx < dst_x.count; ++jx) edge(jx);
}

}  // namespace

void bartlett_merge_rows_separable(const Rgba16* src, WindowAxis src_x, WindowAxis src_y,
                                   int shift_x, int shift_y, Rgba16* dst, WindowAxis dst_x,
                                   WindowAxis dst_y, int row_begin, int row_end, const Formats& f) {
  if (row_begin >= row_end || dst_x.count <= 0) return;
  // Rows cy - 1, cy, cy + 1 of each destination row; cy steps by 2, so the last of one is the
  // first of the next and two rows are filtered per destination row.
  FilteredRow rows[3];
  const int cy0 = 2 * (dst_y.first + row_begin) - shift_y;
  filter_row(src, src_x, src_y, shift_x, dst_x, cy0 - 1, rows[0]);
  const std::int64_t max = full_scale(f.accum_bits);
  for (int jy = row_begin; jy < row_end; ++jy) {
    const int cy = 2 * (dst_y.first + jy) - shift_y;
    if (rows[0].source_row != cy - 1)
      filter_row(src, src_x, src_y, shift_x, dst_x, cy - 1, rows[0]);
    filter_row(src, src_x, src_y, shift_x, dst_x, cy, rows[1]);
    filter_row(src, src_x, src_y, shift_x, dst_x, cy + 1, rows[2]);
    const std::uint64_t *up = rows[0].sums.data(), *mid = rows[1].sums.data(),
                        *down = rows[2].sums.data();
    Rgba16* out = dst + static_cast<std::size_t>(jy) * dst_x.count;
    for (int jx = 0; jx < dst_x.count; ++jx) {
      std::uint32_t q[4];
      for (int c = 0; c < 4; ++c) {
        const std::size_t k = 4 * static_cast<std::size_t>(jx) + c;
        const std::uint64_t s = up[k] + 2 * mid[k] + down[k];
        // (s + 8) >> 4, saturated: round_shift and saturate_unsigned of the kernel.
        q[c] = static_cast<std::uint32_t>(
            std::min<std::int64_t>(static_cast<std::int64_t>((s + 8) >> 4), max));
      }
      out[jx] = {q[0], q[1], q[2], q[3]};
    }
    std::swap(rows[0], rows[2]);  // row cy + 1 is the next destination row's cy - 1
  }
}

}  // namespace erp::hw
