#pragma once
// erp estimate: the architect's figures for one design point. On-chip memory per structure
// comes from the design point's capacities (tlm/design_point.h); cycles, DRAM and link traffic
// and the high-water marks from a run of the structural model (tlm/simulation.h) over the view,
// so they are erp sim's own accounting; logic area and clock from the RTL mapped onto a
// standard-cell library (synthesis.h); SRAM area from the memory bits and a macro density
// (constraints/pipeline.json's sram_um2_per_bit) for comparison, and the RTL's own memories
// (Yosys' $mem cells: words, width, ports) priced by port (constraints/sram.json). The report is
// ARCHITECTURE.md's schema with `area` and `clock`.

#include <array>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "erp/formats.h"
#include "erp/pipeline.h"
#include "estimate/synthesis.h"
#include "reference/renderer.h"
#include "reference/view.h"

namespace erp::estimate {

enum class ViewKind { kPaper, kWorstCase, kExplicit };

struct EstimateRequest {
  std::array<int, 3> volume{256, 256, 256};
  hw::PipelineParams params = hw::kDefaultPipeline;  // P, W, clock, DRAM applied
  hw::Formats formats = hw::kDefaultFormats;
  RenderOptions render;
  double target_fps = 30;
  ViewKind view = ViewKind::kPaper;
  ViewSpec explicit_view;  // with kExplicit
  bool check_sim = false;  // also run the model on the checker phantom and compare
  // Units to synthesise: empty for none; "all" for every kernel, the PE and the shared units.
  std::vector<std::string> units;
  SynthesisSetup synthesis;
  double sram_um2_per_bit = 0;  // the capacities' single-port figure, for comparison
  std::string sram_density_source;
  std::string sram_model;  // the port-aware macro model (constraints/sram.json); empty: that one
  int threads = 0;         // the model's host side; 0: all cores
  std::function<void(const std::string& stage, int done, int total)> progress;
};

// The largest volume the structural model runs (its voxels are held in memory, as erp sim's).
constexpr long long kMaxSimulatedVoxels = 1LL << 30;

// Throws InputError for a design point out of range (named in the message).
void check_request(const EstimateRequest& request);

// The report's "design": the design point as the report names it.
nlohmann::json design_of(const EstimateRequest& request);

// The report. Each run of the model is a child process (one SystemC elaboration each).
nlohmann::json run_estimate(const EstimateRequest& request);

// The units "all" stands for, kernels first, then the PE and the shared units.
const std::vector<std::string>& all_units();

}  // namespace erp::estimate
