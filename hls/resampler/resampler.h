#pragma once
// Resampler: the ray-density change at a region boundary. Back to front, the 3x3 Bartlett merge
// (weights 1,2,1 x 1,2,1 / 16: shifts and one rounding); front to back, the bilinear split (its
// transpose: 1 or 1/2 per axis, one rounding). Rays outside the source window are empty, which
// also starts the rays that widen the destination window.

#include <cstdint>

#include "../shader/shader.h"
#include "erp/formats.h"
#include "erp_fixed.h"

namespace erp::hw {

// Rays [first, first + count) of one lattice axis.
struct WindowAxis {
  std::int32_t first = 0;
  std::int32_t count = 0;
};

// Region i (src) -> region i-1 (dst): ray j of dst is centred on ray 2j - shift of src.
void bartlett_merge(const Rgba16* src, WindowAxis src_x, WindowAxis src_y, int shift_x, int shift_y,
                    Rgba16* dst, WindowAxis dst_x, WindowAxis dst_y, const Formats& f);

// Region i-1 (src) -> region i (dst): ray k of dst continues ray (k + shift) / 2 of src when
// k + shift is even and averages the two around it otherwise, per axis.
void bilinear_split(const Rgba16* src, WindowAxis src_x, WindowAxis src_y, int shift_x, int shift_y,
                    Rgba16* dst, WindowAxis dst_x, WindowAxis dst_y, const Formats& f);

}  // namespace erp::hw
