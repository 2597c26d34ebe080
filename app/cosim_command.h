#pragma once

#include <CLI/CLI.hpp>

namespace erp::app {

// `erp cosim --rtl STAGE[,STAGE...]|all`: a frame through the kernels burst by burst
// (tlm/staged_frame.h), those stages as Verilated RTL.
void add_cosim_command(CLI::App& app);

}  // namespace erp::app
