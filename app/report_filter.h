#pragma once
// The report's effective filter of two cascaded Bartlett merges (the paper's equation 6: one
// 9-tap tent), measured from impulses through the float merge and the fixed-point resampler.

#include <nlohmann/json.hpp>

namespace erp::app {

nlohmann::json measure_cascaded_merges();

}  // namespace erp::app
