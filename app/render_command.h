#pragma once

#include <CLI/CLI.hpp>

namespace erp::app {

// `erp render`: one frame of the reference (float) model to an image, a baseplane and stats.
void add_render_command(CLI::App& app);

}  // namespace erp::app
