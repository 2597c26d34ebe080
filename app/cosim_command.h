#pragma once

#include <CLI/CLI.hpp>

namespace erp::app {

// `erp cosim --rtl STAGE[,STAGE...]|all`: `erp sim` with those kernels run as Verilated RTL.
void add_cosim_command(CLI::App& app);

}  // namespace erp::app
