#pragma once
// The float renderer's inner loops over a row of ray columns, in portable SIMD (Highway, the
// widest vectors this CPU has, chosen at run time). Each does in vectors exactly the float
// operations the scalar definition beside it in the comment does, in the same order.

#include <cstddef>

namespace erp {

// The slice's voxel row `in` interpolated along x at each ray column:
// out[c] = in[index[c]] + frac[c] * (in[index[c] + 1] - in[index[c]]).
void interpolate_row(const float* in, const int* index, const float* frac, float* out,
                     std::size_t n);

// Each sample of a ray row between two interpolated voxel rows,
// value[c] = top[c] + fy * (bottom[c] - top[c]), and whether the transfer function can make it
// anything but transparent: f = value[c] * scale lies in [lo[k], hi[k]) for some k < ranges.
// Lists those columns in `visible` (ascending) and returns how many.
std::size_t sample_row(const float* top, const float* bottom, float fy, float scale,
                       const float* lo, const float* hi, int ranges, float* value, int* visible,
                       std::size_t n);

}  // namespace erp
