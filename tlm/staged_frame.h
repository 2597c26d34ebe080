#pragma once
// Co-simulation's frame: the kernels burst by burst on one SystemC thread, some of them
// Verilated RTL (erp cosim). Per region the stepper's burst, per slice every PE's sampler,
// shader and compositor bursts (staged_slice.h), per boundary the resampler's; the frame is
// the golden engine's buffer, updated only by what the kernels return, and its time is what
// the kernels take, the RTL's cycles for the RTL stages. The structural model of the whole
// array is erp sim's (pe_array.h).

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "erp/pipeline.h"
#include "host/golden_frame.h"
#include "tlm/stage_kernels.h"

namespace erp::tlm_model {

struct StagedOptions {
  hw::PipelineParams params = hw::kDefaultPipeline;
  int pes = 1;
  // Builds the kernels once the frame's registers are known (may throw InputError).
  std::function<std::unique_ptr<StageKernels>(const hw::FrameRegisters&)> make_kernels;
  std::string trace_path;  // VCD of every RTL instance's pins, or empty
};

struct StagedResult {
  host::GoldenFrame frame;
  StageTallies tallies{};
  long long table_cycles = 0, cycles = 0, samples = 0;
  double wall_seconds = 0;
  std::unique_ptr<StageKernels> kernels;
  nlohmann::json report;  // cycles, samples, stages, content hash, plan, formats
};

// One SystemC elaboration per process.
StagedResult run_staged_frame(const Scene& scene, const RenderOptions& options,
                              const hw::Formats& formats, StagedOptions staged, ThreadPool& pool);

}  // namespace erp::tlm_model
