#pragma once

#include <string>

#include "host/precision_search.h"

namespace erp::host {

// One panel per swept format: PSNR against width, the budget line, each width green when it
// meets the whole budget (PSNR and max error) and red when not, the joint choice in blue.
// Written through OpenImageIO by extension, atomically.
void write_precision_plot(const PrecisionReport& report, const std::string& path);

}  // namespace erp::host
