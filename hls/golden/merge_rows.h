#pragma once
// The C simulation's Bartlett merge at a region boundary: the resampler kernel's 3x3 filter
// (bartlett_merge_rows, hls/resampler/resampler.h) computed separably, each source row filtered
// along x once and three filtered rows summed along y. The integer sums are the kernel's exactly
// (tests/test_golden.cpp holds the two equal); the kernel's form, one window of nine taps per
// ray, is the one synthesised, and this only makes the golden frame cheaper to compute.

#include "../resampler/resampler.h"

namespace erp::hw {

// Rows [row_begin, row_end) of `dst`, as bartlett_merge_rows writes them.
void bartlett_merge_rows_separable(const Rgba16* src, WindowAxis src_x, WindowAxis src_y,
                                   int shift_x, int shift_y, Rgba16* dst, WindowAxis dst_x,
                                   WindowAxis dst_y, int row_begin, int row_end, const Formats& f);

}  // namespace erp::hw
