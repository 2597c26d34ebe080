#pragma once

#include <CLI/CLI.hpp>

namespace erp::app {

// `erp sim`: frames through the structural SystemC model of the array, with the timing,
// memory and traffic report of ARCHITECTURE.md's schema.
void add_sim_command(CLI::App& app);

}  // namespace erp::app
