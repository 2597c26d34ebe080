#pragma once
// Combine unit, the end of a front-to-back frame: each region's own part over the Bartlett
// merge of everything behind it, from the back. One step of that: the merge unit resamples the
// back part (`behind`, the back region's window) into the front region's window, and the
// compositor puts the front part's ray (`front`) over each merged ray, as FrameEngine::finish.

#include <cstdint>

#include "../compositor/compositor.h"
#include "../merge_unit/merge_unit.h"
#include "hls_stream.h"

namespace erp::hw {

// Vitis top, started by ap_ctrl_hs once per region boundary, with the merge unit's registers.
// `behind` carries src_x_count * src_y_count rays and `front` dst_x_count * dst_y_count, both
// row by row; `combined` receives dst_x_count * dst_y_count.
void combine_unit(std::int32_t src_x_first, std::int32_t src_x_count, std::int32_t src_y_first,
                  std::int32_t src_y_count, std::int32_t dst_x_first, std::int32_t dst_x_count,
                  std::int32_t dst_y_first, std::int32_t dst_y_count, std::int32_t shift_x,
                  std::int32_t shift_y, hls::stream<Rgba16>& behind, hls::stream<Rgba16>& front,
                  hls::stream<Rgba16>& combined);

}  // namespace erp::hw
