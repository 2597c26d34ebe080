#include "resampler.h"

namespace erp::hw {
namespace {

bool inside(WindowAxis w, int k) { return k >= w.first && k < w.first + w.count; }

}  // namespace

MergeWindow merge_window(const Rgba16* src, WindowAxis src_x, WindowAxis src_y, int cx, int cy) {
  MergeWindow w;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      Rgba16& tap = w.tap[(dy + 1) * 3 + dx + 1];
      tap = {};
      if (!inside(src_y, cy + dy) || !inside(src_x, cx + dx)) continue;
      tap = src[static_cast<std::size_t>(cy + dy - src_y.first) * src_x.count +
                (cx + dx - src_x.first)];
    }
  }
  return w;
}

void merge_windows(const Rgba16* src, WindowAxis src_x, WindowAxis src_y, int shift_x, int shift_y,
                   WindowAxis dst_x, WindowAxis dst_y, std::vector<MergeWindow>& windows) {
  windows.clear();
  windows.reserve(static_cast<std::size_t>(dst_x.count) * dst_y.count);
  for (int jy = 0; jy < dst_y.count; ++jy) {
    for (int jx = 0; jx < dst_x.count; ++jx) {
      windows.push_back(merge_window(src, src_x, src_y, 2 * (dst_x.first + jx) - shift_x,
                                     2 * (dst_y.first + jy) - shift_y));
    }
  }
}

void bartlett_merge(const Rgba16* src, WindowAxis src_x, WindowAxis src_y, int shift_x, int shift_y,
                    Rgba16* dst, WindowAxis dst_x, WindowAxis dst_y, const Formats& f,
                    std::vector<MergeWindow>* windows) {
  bartlett_merge_rows(src, src_x, src_y, shift_x, shift_y, dst, dst_x, dst_y, 0, dst_y.count, f,
                      windows);
}

void bartlett_merge_rows(const Rgba16* src, WindowAxis src_x, WindowAxis src_y, int shift_x,
                         int shift_y, Rgba16* dst, WindowAxis dst_x, WindowAxis dst_y,
                         int row_begin, int row_end, const Formats& f,
                         std::vector<MergeWindow>* windows) {
merge_rows:
  for (int jy = row_begin; jy < row_end; ++jy) {
    const int cy = 2 * (dst_y.first + jy) - shift_y;
  merge_rays:
    for (int jx = 0; jx < dst_x.count; ++jx) {
#pragma HLS PIPELINE II = 1
      const MergeWindow w = merge_window(src, src_x, src_y, 2 * (dst_x.first + jx) - shift_x, cy);
      dst[static_cast<std::size_t>(jy) * dst_x.count + jx] = bartlett_filter(w, f);
      if (windows) windows->push_back(w);
    }
  }
}

void resampler(hls::stream<MergeWindow>& windows, hls::stream<Rgba16>& rays) {
  // clang-format off
#pragma HLS INTERFACE mode=axis port=windows
#pragma HLS INTERFACE mode=axis port=rays
#pragma HLS INTERFACE mode=ap_ctrl_none port=return
#pragma HLS PIPELINE II = 1
  // clang-format on
  rays.write(bartlett_filter(windows.read(), kDefaultFormats));
}

void bilinear_split(const Rgba16* src, WindowAxis src_x, WindowAxis src_y, int shift_x, int shift_y,
                    Rgba16* dst, WindowAxis dst_x, WindowAxis dst_y, const Formats& f) {
  bilinear_split_rows(src, src_x, src_y, shift_x, shift_y, dst, dst_x, dst_y, 0, dst_y.count, f);
}

void bilinear_split_rows(const Rgba16* src, WindowAxis src_x, WindowAxis src_y, int shift_x,
                         int shift_y, Rgba16* dst, WindowAxis dst_x, WindowAxis dst_y,
                         int row_begin, int row_end, const Formats& f) {
split_rows:
  for (int ky = row_begin; ky < row_end; ++ky) {
    int py[2];
    split_parents(dst_y.first + ky, shift_y, py);
  split_rays:
    for (int kx = 0; kx < dst_x.count; ++kx) {
#pragma HLS PIPELINE II = 1
      int px[2];
      split_parents(dst_x.first + kx, shift_x, px);
      SplitWindow w;
      for (int iy = 0; iy < 2; ++iy) {
        for (int ix = 0; ix < 2; ++ix) {
          Rgba16& tap = w.tap[iy * 2 + ix];
          tap = {};
          if (!inside(src_y, py[iy]) || !inside(src_x, px[ix])) continue;
          tap = src[static_cast<std::size_t>(py[iy] - src_y.first) * src_x.count +
                    (px[ix] - src_x.first)];
        }
      }
      dst[static_cast<std::size_t>(ky) * dst_x.count + kx] = split_filter(w, f);
    }
  }
}

}  // namespace erp::hw
