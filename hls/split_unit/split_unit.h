#pragma once
// Split unit, the resampler's front-to-back path between regions: the front region's rays
// stream in in raster order, the back region's split rays stream out in raster order. Two line
// buffers hold the last two source rows (by row parity); once a source row is in, the split
// rows whose lower parent it is leave, each ray the rounded mean of its four parents (a ray
// that continues one parent along an axis names it twice there), as bilinear_split() does.
// Rays outside the source window are empty.

#include <cstdint>

#include "../resampler/resampler.h"
#include "erp/formats.h"
#include "hls_stream.h"

namespace erp::hw {

// Line-buffer words: the parents of one split row, half the back window's width plus two.
constexpr int kMaxSplitLine = 2048;

// Vitis top, started by ap_ctrl_hs once per region boundary. Registers, as plain wires: the
// source (front) window, the destination (back) window and the back region's shift, as in
// bilinear_split(). `source` carries src_x_count * src_y_count rays, row by row; `split`
// receives dst_x_count * dst_y_count.
void split_unit(std::int32_t src_x_first, std::int32_t src_x_count, std::int32_t src_y_first,
                std::int32_t src_y_count, std::int32_t dst_x_first, std::int32_t dst_x_count,
                std::int32_t dst_y_first, std::int32_t dst_y_count, std::int32_t shift_x,
                std::int32_t shift_y, hls::stream<Rgba16>& source, hls::stream<Rgba16>& split);

}  // namespace erp::hw
