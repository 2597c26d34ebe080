#pragma once

#include <CLI/CLI.hpp>

namespace erp::app {

// `erp phantom SPEC --out FILE`: writes a built-in phantom as NRRD, NIfTI or raw.
void add_phantom_command(CLI::App& app);

}  // namespace erp::app
