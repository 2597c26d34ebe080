#pragma once

#include <CLI/CLI.hpp>

namespace erp::app {

// `erp sim`: one frame through the SystemC TLM pipeline, with its timing and traffic report.
void add_sim_command(CLI::App& app);

}  // namespace erp::app
