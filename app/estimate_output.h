#pragma once
// What erp estimate writes for a design point or a sweep, whether its points ran in this process,
// as local --jobs processes or as Slurm array tasks: the report (one point's, or {"points":
// [...]}), one CSV row a point, the summary page, and a line a point on stderr. A failed point of a
// distributed sweep is {"design": ..., "failed": {...}} in the report and "failed" in the CSV.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace erp::app {

struct EstimateOutputs {
  std::string json;  // required
  std::string csv;   // each optional: "" for none
  std::string html;  // a folder
};

// One CSV row a design point, the columns the plots read, and its status (ok or failed).
std::string estimate_csv(const std::vector<nlohmann::json>& points);

// Every file or none: the page first (it may fail on a missing matplotlib), then the rest.
void write_estimate_outputs(const EstimateOutputs& outputs,
                            const std::vector<nlohmann::json>& points);

// A line a design point ("erp estimate: 32x32x32, 2 PE(s): ...") and one naming the files.
void print_estimate_summary(const EstimateOutputs& outputs,
                            const std::vector<nlohmann::json>& points);

}  // namespace erp::app
