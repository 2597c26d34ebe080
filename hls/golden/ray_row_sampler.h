#pragma once
// The C simulation's sampling of one row of rays: the sampler kernel's exact integer bilinear
// (sample_voxels, hls/sampler/sampler.h) on every ray, vector-wide in portable SIMD (Highway,
// the widest vectors this CPU has, chosen at run time). Not a kernel: the synthesised sampler is
// hls/sampler/ and hls/rtl/; this only makes the golden frame cheaper to compute, with the same
// integers (tests/test_golden.cpp holds it equal to sample_voxels).

#include <cstddef>
#include <cstdint>

#include "../shader/shader.h"

namespace erp::hw {

// For each k < n: samples[k] = sample_voxels(top[i], top[i + 1], top[nx + i], top[nx + i + 1],
// weight[k], wy) with i = index[k] (0 <= i <= nx - 2; top's row and the next one are read), for
// weights in 2^-weight_bits (2 <= weight_bits <= 16) and voxels of at most 16 bits. Lists in
// `visible` (ascending) the k whose sample has a non-zero alpha in `rgba` (4 words an entry, alpha
// last) and returns how many. Taps that rise by less than a vector's width of voxels (every
// ray spacing below one voxel) read the two rows with vector loads; others are gathered.
// `runs`, when it has a count >= 0, must list exactly the entries of non-zero alpha: the test is
// then a range compare instead of a table read.
struct AlphaRuns;
std::size_t sample_ray_row(const std::uint16_t* top, int nx, const std::int32_t* index,
                           const std::int32_t* weight, std::int32_t wy, int weight_bits,
                           const std::uint16_t (*rgba)[4], const AlphaRuns& runs,
                           std::int32_t* samples, std::int32_t* visible, std::size_t n);

// Front to back, the rays k < n of a row that still take a sample: those whose opacity
// opacity_through(in_front[k], buffer[k].a) is below `termination`. Lists them in `rays`
// (ascending), their taps (index[k], weight[k]) in `live_index` and `live_weight`, and returns
// how many.
std::size_t live_ray_taps(const std::uint32_t* in_front, const Rgba16* buffer,
                          std::uint32_t termination, const Formats& f, const std::int32_t* index,
                          const std::int32_t* weight, std::int32_t* rays, std::int32_t* live_index,
                          std::int32_t* live_weight, std::size_t n);

// The table entries of non-zero alpha as runs [lo, hi], when there are at most kMax of them (a
// transfer function's few opaque ranges); count is -1 for a table with more.
struct AlphaRuns {
  static constexpr int kMax = 4;
  int count = -1;
  std::int32_t lo[kMax] = {0, 0, 0, 0}, hi[kMax] = {0, 0, 0, 0};
};
AlphaRuns alpha_runs(const std::uint16_t (*rgba)[4], int entries);

}  // namespace erp::hw
