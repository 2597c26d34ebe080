#pragma once
// Merge unit, the resampler's back-to-front path between regions: the back region's rays
// stream in in raster order, the front region's merged rays stream out in raster order. The
// 3x3 window of each merged ray is gathered on the way, in two line buffers (the two grid rows
// above the incoming one) and a 3x3 window register, so every source ray is read once; the
// filter is the resampler's Bartlett filter. Rays outside the source window are empty.

#include <cstdint>

#include "../resampler/resampler.h"
#include "erp/formats.h"
#include "hls_stream.h"

namespace erp::hw {

// Line-buffer words: one row of the gathering grid, 2 * (front window width) + 1 rays.
constexpr int kMaxMergeLine = 2048;

// The walk's length along one axis, a step a clock: from the first of the source window and
// the gathering grid (one ray before the first window centre, 2 * dst_first - shift) to the
// last of either, as merge_unit's loops run.
inline int merge_walk_span(int src_first, int src_count, int dst_first, int dst_count, int shift) {
  const int grid_first = 2 * dst_first - shift - 1, grid_last = grid_first + 2 * dst_count;
  const int src_last = src_first + src_count - 1;
  return (grid_last > src_last ? grid_last : src_last) -
         (grid_first < src_first ? grid_first : src_first) + 1;
}

// Vitis top, started by ap_ctrl_hs once per region boundary. Registers, as plain wires: the
// source (back) window, the destination (front) window and the back region's shift, as in
// bartlett_merge(). `source` carries src_x_count * src_y_count rays, row by row; `merged`
// receives dst_x_count * dst_y_count.
void merge_unit(std::int32_t src_x_first, std::int32_t src_x_count, std::int32_t src_y_first,
                std::int32_t src_y_count, std::int32_t dst_x_first, std::int32_t dst_x_count,
                std::int32_t dst_y_first, std::int32_t dst_y_count, std::int32_t shift_x,
                std::int32_t shift_y, hls::stream<Rgba16>& source, hls::stream<Rgba16>& merged);

}  // namespace erp::hw
