#pragma once
// The C simulation's sampling of one row of rays: the sampler kernel's exact integer bilinear
// (sample_voxels, hls/sampler/sampler.h) on every ray, vector-wide in portable SIMD (Highway,
// the widest vectors this CPU has, chosen at run time). Not a kernel: the synthesised sampler is
// hls/sampler/ and hls/rtl/; this only makes the golden frame cheaper to compute, with the same
// integers (tests/test_golden.cpp holds it equal to sample_voxels).

#include <cstddef>
#include <cstdint>

namespace erp::hw {

// For each k < n: samples[k] = sample_voxels(top[i], top[i + 1], top[nx + i], top[nx + i + 1],
// weight[k], wy) with i = index[k] (0 <= i <= nx - 2; top's row and the next one are read), for
// weights in 2^-weight_bits (2 <= weight_bits <= 16) and voxels of at most 16 bits. Lists in
// `visible` (ascending) the k whose sample has a non-zero alpha in `rgba` (4 words an entry, alpha
// last) and returns how many.
std::size_t sample_ray_row(const std::uint16_t* top, int nx, const std::int32_t* index,
                           const std::int32_t* weight, std::int32_t wy, int weight_bits,
                           const std::uint16_t (*rgba)[4], std::int32_t* samples,
                           std::int32_t* visible, std::size_t n);

}  // namespace erp::hw
