#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "reference/renderer.h"

namespace erp {

// The plan as JSON: major axis, e, regions with slice ranges, windows and lattice offsets, and
// the baseplane geometry.
nlohmann::json plan_json(const RenderPlan& plan);

// Per-slice in-volume sample counts and their totals.
nlohmann::json samples_json(const RenderResult& result);

// Writes a file atomically (beside the target, then renamed); throws InputError on failure.
void write_text(const std::string& path, const std::string& content);
void write_json(const std::string& path, const nlohmann::json& json);

}  // namespace erp
