#pragma once
// erp estimate --html's summary page: the chosen design point's figures and memory, a comparison
// with VolumePro 500 and EM-Cube, every design point of the run, and the plots
// scripts/estimate_plots.py drew from the CSV beside it.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace erp::app {

// `points`: the run's reports (the first is the chosen design point); `plots`: plots.json.
std::string estimate_page(const std::vector<nlohmann::json>& points, const nlohmann::json& plots);

}  // namespace erp::app
