#pragma once

#include <CLI/CLI.hpp>

namespace erp::app {

// erp estimate: on-chip memory, DRAM and link traffic, cycles, logic area and clock of a design
// point, or of a sweep of them.
void add_estimate_command(CLI::App& app);

}  // namespace erp::app
