#pragma once
// One slice through the PE kernels burst by burst, for co-simulation: the in-volume rays are
// split over the PEs by voxel column (as the TLM model assigns them), every PE's sampler loads
// the slice and samples its rays, the transparent samples drop out, the gradients are
// interpolated, the shader colours the rest and the compositor folds them into the buffer.
// The same arithmetic as hw::composite_rows, so the buffer ends bit-identical.

#include <systemc>

#include "hls/golden/engine.h"
#include "tlm/ownership.h"
#include "tlm/stage_kernels.h"

namespace tlm_utils {
class tlm_quantumkeeper;
}

namespace erp::tlm_model {

// Returns the samples taken (rays past the termination opacity take none).
long long composite_slice(const hw::FrameRegisters& regs, const hw::ShaderTables& tables,
                          const hw::VoxelMemory& volume, const hw::SliceWork& work,
                          hw::FrameEngine& engine, int pes, StageRunner& runner,
                          tlm_utils::tlm_quantumkeeper& qk);

}  // namespace erp::tlm_model
