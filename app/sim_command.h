#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "app/model_options.h"
#include "app/scene_options.h"
#include "tlm/simulation.h"

namespace erp::app {

struct SimArgs {
  SceneOptions scene;
  ModelOptions model;
  std::string out = "erp_sim.png", baseplane, report, trace, slice_load;
  int pes = 1, fifo_depth = 0, threads = 0;
  double clock_mhz = 0, stall = 0;
  unsigned long long seed = 1;
};

// The options `erp sim` and `erp cosim` share; `out` is the default image name.
void add_sim_options(CLI::App& cmd, SimArgs& args);

// Co-simulation hooks: what builds the kernels (see SimOptions::make_kernels), and what adds
// to the report and the summary once the frame is done.
struct SimExtension {
  std::function<std::unique_ptr<tlm_model::StageKernels>(const hw::FrameRegisters&,
                                                         const tlm_model::PipelineConfig&)>
      make_kernels;
  std::function<void(const tlm_model::SimResult&, nlohmann::json& report)> finish;
};

// Runs one frame through the pipeline and writes the image, baseplane and report.
void run_sim(const SimArgs& args, const char* command, const SimExtension& extension = {});

// `erp sim`: one frame through the SystemC TLM pipeline, with its timing and traffic report.
void add_sim_command(CLI::App& app);

}  // namespace erp::app
