#pragma once

#include <CLI/CLI.hpp>

namespace erp::app {

// `erp precision`: the narrowest bit widths that keep the golden image within a budget.
void add_precision_command(CLI::App& app);

}  // namespace erp::app
