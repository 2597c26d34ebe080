#pragma once
// The slice fetcher's row window for a sectioned frame: per slice in processing order, the
// voxel rows the strip's rays reach. The address generator steps each region's first and last
// in-volume ray rows as the PEs' steppers do; the strip reads only those rows (and, shading,
// the gradient stencil's), so the column banks hold a strip, not a slice.

#include <vector>

#include "hls/golden/golden.h"
#include "host/sections.h"

namespace erp::tlm_model {

// The rows of each slice's voxels, in processing order: the bilinear footprints of the slice's
// in-volume rays; with shading, those of the slices either side too (the z stencil of the
// gradients sampled there) and a row either way (the y stencil). Empty where no ray samples.
std::vector<host::RowSpan> strip_rows(const hw::FrameRegisters& regs);

}  // namespace erp::tlm_model
