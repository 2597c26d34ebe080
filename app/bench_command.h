#pragma once

#include <CLI/CLI.hpp>

namespace erp::app {

// `erp bench`: frame time and samples/s of each method on the paper view.
void add_bench_command(CLI::App& app);

}  // namespace erp::app
