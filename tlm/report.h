#pragma once
// The report erp sim writes, in the schema of ARCHITECTURE.md shared with erp cosim and
// erp estimate: design, frame, memory, dram, links, pes and, per frame of an orbit, frames.
// With an orbit, frame/dram/links/pes are the worst frame's (most cycles), memory the largest
// high-water marks of any frame.

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "tlm/design_point.h"
#include "tlm/pe_array.h"

namespace erp::tlm_model {

struct SimResult;
struct SimOptions;

// The figures of one frame, as the schema names them.
struct FrameFigures {
  long long cycles = 0;
  double seconds = 0, fps = 0, samples_per_cycle = 0;
  std::string bound;
  // Per bound: the share of the frame the PEs spent on it (the largest is the bound).
  std::map<std::string, double> busy;
  std::map<std::string, double> utilisation;  // dram, slice_path, link (busiest): time busy
};
FrameFigures frame_figures(const FrameCounters& c, const DesignPoint& d);

nlohmann::json design_json(const DesignPoint& d);
nlohmann::json make_report(const SimResult& result, const std::map<std::string, Capacity>& caps,
                           const SimOptions& sim);

}  // namespace erp::tlm_model
