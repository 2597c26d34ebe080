#pragma once

#include <CLI/CLI.hpp>

namespace erp::app {

// `erp report --out DIR`: the paper's figures reproduced as an HTML page (report_page.h).
void add_report_command(CLI::App& app);

}  // namespace erp::app
