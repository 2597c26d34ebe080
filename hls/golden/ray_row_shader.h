#pragma once
// The C simulation's Phong shading of a row's visible samples: the shader kernel's exact
// integers (shade_sample with regs.phong, hls/shader/shader.h) for a batch of samples at once,
// in portable SIMD (Highway, chosen at run time). Not a kernel: the synthesised shader is
// hls/shader/ and hls/rtl/; this only makes the golden frame cheaper to compute
// (tests/test_golden.cpp holds it equal to shade_sample on every format's edges).

#include <cstddef>
#include <cstdint>

#include "../shader/shader.h"

namespace erp::hw {

// The batch's inputs and outputs, one array a field (structure of arrays), n entries each.
struct ShadeBatch {
  const std::int32_t* sample = nullptr;  // voxel_bits sample: the RGBA table's index
  const std::int32_t* gradient[3] = {};  // sample_gradient() per axis
  std::uint32_t* colour[4] = {};         // premultiplied r, g, b, a in accum_bits
};

// colour[c][k] = shade_sample(sample[k], gradient[.][k], tables, regs, f) with Phong shading,
// for every k < n.
void shade_ray_row(const ShadeBatch& batch, const ShaderTables& tables, const ShaderRegisters& regs,
                   const Formats& f, std::size_t n);

// The batch's corrected double estimate of the highest set bit alone, lane-wise over n values
// (for tests): top[k] = highest_bit(x[k]) for 0 < x < 2^63.
void shading_highest_bits(const std::uint64_t* x, std::int64_t* top, std::size_t n);

}  // namespace erp::hw
