#pragma once
// What both erp executables share around their subcommands: the one-line error and exit
// status 2 for bad input, 1 for an internal error.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace erp::app {

// Parses and runs `app`'s subcommands, turning every error into one stderr line.
int run_cli(CLI::App& app, int argc, char** argv);

// The path of executable `name` in the folder of the running one (erp-sim beside erp).
std::string sibling_executable(const char* name);

}  // namespace erp::app
