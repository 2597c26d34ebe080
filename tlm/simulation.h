#pragma once
// One frame through the SystemC pipeline: host-side quantisation as for the golden model, the
// modules built and run, the baseplane warped with the reference warp, and the report.
// SystemC elaborates once per process, so one simulation per process.

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "host/golden_frame.h"
#include "tlm/pipeline.h"

namespace erp::tlm_model {

struct SimOptions {
  PipelineConfig pipeline;
  // Co-simulation: builds the kernels the pipeline runs burst by burst, once the frame's
  // registers are known (may throw InputError on a frame the kernels cannot take).
  std::function<std::unique_ptr<StageKernels>(const hw::FrameRegisters&, const PipelineConfig&)>
      make_kernels;
  std::string trace_path;  // VCD of FIFO level, slice and samples, or empty
  bool progress = true;    // a progress line on stderr for runs longer than a few seconds
};

struct SimResult {
  host::GoldenFrame frame;  // image, baseplane words and hashes, as the golden model's
  PipelineCounters counters;
  nlohmann::json report;
  double wall_seconds = 0;
  std::unique_ptr<StageKernels> kernels;  // what make_kernels built, after the run
};

// Throws InputError on options out of range (PEs, FIFO depth, clock).
void check_sim_options(const SimOptions& sim);

// With make_kernels set, the report gains "stages": each kernel's cycles next to the
// TLM model's estimate of the same bursts.
SimResult run_simulation(const Scene& scene, const RenderOptions& options,
                         const hw::Formats& formats, const SimOptions& sim, ThreadPool& pool);

}  // namespace erp::tlm_model
