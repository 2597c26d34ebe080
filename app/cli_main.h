#pragma once
// What both erp executables share around their subcommands: the one-line error and exit
// status 2 for bad input, 1 for an internal error or a run that finished with failures.

#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace erp::app {

// A run that finished and wrote its outputs, with some of its parts failed (a sweep's points):
// one stderr line, exit status 1.
class PartialFailure : public std::runtime_error {
 public:
  explicit PartialFailure(const std::string& message) : std::runtime_error(message) {}
};

// Parses and runs `app`'s subcommands, turning every error into one stderr line.
int run_cli(CLI::App& app, int argc, char** argv);

// The running executable's absolute path (/proc/self/exe; "" if it cannot be read).
std::string self_executable();

// The path of executable `name` in the folder of the running one (erp-sim beside erp).
std::string sibling_executable(const char* name);

// The arguments run_cli parsed, the program's name first.
const std::vector<std::string>& command_line();

}  // namespace erp::app
