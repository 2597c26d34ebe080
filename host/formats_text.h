#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "erp/formats.h"

namespace erp::host {

// Applies "name=bits[,name=bits...]" overrides (names as in constraints/formats.json) to
// `formats`; throws InputError naming a bad entry.
hw::Formats parse_format_overrides(const std::string& text, hw::Formats formats);

nlohmann::json formats_json(const hw::Formats& formats);

}  // namespace erp::host
