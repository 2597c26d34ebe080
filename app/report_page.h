#pragma once
// The report's HTML page, written from the figures' JSON (report.json in the report folder) and
// the images and plots beside it.

#include <nlohmann/json.hpp>
#include <string>

namespace erp::app {

std::string report_page(const nlohmann::json& report);

}  // namespace erp::app
