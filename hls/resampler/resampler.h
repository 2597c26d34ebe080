#pragma once
// Resampler: the ray-density change at a region boundary. Back to front, the 3x3 Bartlett merge
// (weights 1,2,1 x 1,2,1 / 16: shifts and one rounding); front to back, the bilinear split (its
// transpose: 1 or 1/2 per axis, one rounding). Rays outside the source window are empty, which
// also starts the rays that widen the destination window.

#include <cstdint>
#include <vector>

#include "../shader/shader.h"
#include "erp/formats.h"
#include "erp_fixed.h"
#include "hls_stream.h"

namespace erp::hw {

// Rays [first, first + count) of one lattice axis.
struct WindowAxis {
  std::int32_t first = 0;
  std::int32_t count = 0;
};

// The nine rays around a merged ray's centre, row by row from (-1,-1) to (+1,+1); rays outside
// the source window are empty (zero).
struct MergeWindow {
  Rgba16 tap[9];
};

// The 3x3 Bartlett filter of a window: (sum of w * v + 8) >> 4, weights 1,2,1 x 1,2,1.
inline Rgba16 bartlett_filter(const MergeWindow& w, const Formats& f) {
  static const std::int64_t kWeight[9] = {1, 2, 1, 2, 4, 2, 1, 2, 1};
  std::int64_t sum[4] = {0, 0, 0, 0};
  for (int t = 0; t < 9; ++t) {
    sum[0] += kWeight[t] * w.tap[t].r, sum[1] += kWeight[t] * w.tap[t].g;
    sum[2] += kWeight[t] * w.tap[t].b, sum[3] += kWeight[t] * w.tap[t].a;
  }
  auto q = [&](std::int64_t x) {
    return static_cast<std::uint32_t>(saturate_unsigned(round_shift(x, 4), f.accum_bits));
  };
  return {q(sum[0]), q(sum[1]), q(sum[2]), q(sum[3])};
}

// The four parents of a split ray (y-major: (x0,y0), (x1,y0), (x0,y1), (x1,y1)); a ray that
// continues one parent along an axis names it twice there. Missing parents are empty.
struct SplitWindow {
  Rgba16 tap[4];
};

// The bilinear split of a window: (sum of the four taps + 2) >> 2.
inline Rgba16 split_filter(const SplitWindow& w, const Formats& f) {
  std::int64_t sum[4] = {0, 0, 0, 0};
  for (const Rgba16& t : w.tap) sum[0] += t.r, sum[1] += t.g, sum[2] += t.b, sum[3] += t.a;
  auto q = [&](std::int64_t x) {
    return static_cast<std::uint32_t>(saturate_unsigned(round_shift(x, 2), f.accum_bits));
  };
  return {q(sum[0]), q(sum[1]), q(sum[2]), q(sum[3])};
}

// The parents along one axis of split child k: (k + shift) / 2 twice, or floor and floor + 1.
inline void split_parents(int k, int shift, int out[2]) {
  const int twice = k + shift;
  out[0] = floor_half(twice);
  out[1] = (twice & 1) ? out[0] + 1 : out[0];
}

// Vitis top: the merged ray of one window. Free-running (ap_ctrl_none), as the RTL is: it has
// only its two streams, and each call is one window.
void resampler(hls::stream<MergeWindow>& windows, hls::stream<Rgba16>& rays);

// The window of the merged ray centred on source ray (cx, cy).
MergeWindow merge_window(const Rgba16* src, WindowAxis src_x, WindowAxis src_y, int cx, int cy);

// Every window of a merge in output order: what a streaming resampler is fed.
void merge_windows(const Rgba16* src, WindowAxis src_x, WindowAxis src_y, int shift_x, int shift_y,
                   WindowAxis dst_x, WindowAxis dst_y, std::vector<MergeWindow>& windows);

// Region i (src) -> region i-1 (dst): ray j of dst is centred on ray 2j - shift of src.
// `windows`, when given, receives every window in output order (for replays).
void bartlett_merge(const Rgba16* src, WindowAxis src_x, WindowAxis src_y, int shift_x, int shift_y,
                    Rgba16* dst, WindowAxis dst_x, WindowAxis dst_y, const Formats& f,
                    std::vector<MergeWindow>* windows = nullptr);
// Rows [row_begin, row_end) of bartlett_merge's dst alone: row bands may run concurrently.
void bartlett_merge_rows(const Rgba16* src, WindowAxis src_x, WindowAxis src_y, int shift_x,
                         int shift_y, Rgba16* dst, WindowAxis dst_x, WindowAxis dst_y,
                         int row_begin, int row_end, const Formats& f,
                         std::vector<MergeWindow>* windows = nullptr);

// Region i-1 (src) -> region i (dst): ray k of dst continues ray (k + shift) / 2 of src when
// k + shift is even and averages the two around it otherwise, per axis.
void bilinear_split(const Rgba16* src, WindowAxis src_x, WindowAxis src_y, int shift_x, int shift_y,
                    Rgba16* dst, WindowAxis dst_x, WindowAxis dst_y, const Formats& f);
// Rows [row_begin, row_end) of bilinear_split's dst alone.
void bilinear_split_rows(const Rgba16* src, WindowAxis src_x, WindowAxis src_y, int shift_x,
                         int shift_y, Rgba16* dst, WindowAxis dst_x, WindowAxis dst_y,
                         int row_begin, int row_end, const Formats& f);

}  // namespace erp::hw
