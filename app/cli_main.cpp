#include "app/cli_main.h"

#include <unistd.h>

#include <exception>
#include <iostream>
#include <string>

#include "reference/error.h"

namespace erp::app {
namespace {

std::vector<std::string>& parsed_arguments() {
  static std::vector<std::string> arguments;
  return arguments;
}

std::string one_line(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace

std::string self_executable() {
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  return n > 0 ? std::string(self, static_cast<std::size_t>(n)) : std::string();
}

std::string sibling_executable(const char* name) {
  const std::string path = self_executable();
  if (path.empty()) return name;
  return path.substr(0, path.find_last_of('/') + 1) + name;
}

const std::vector<std::string>& command_line() { return parsed_arguments(); }

int run_cli(CLI::App& app, int argc, char** argv) {
  parsed_arguments().assign(argv, argv + argc);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "erp: error: " << one_line(e.what()) << "\n";
    return 2;
  } catch (const erp::InputError& e) {
    std::cerr << "erp: error: " << one_line(e.what()) << "\n";
    return 2;
  } catch (const PartialFailure& e) {
    std::cerr << "erp: error: " << one_line(e.what()) << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "erp: error: out of memory\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "erp: internal error: " << one_line(e.what()) << "\n";
    return 1;
  }
  return 0;
}

}  // namespace erp::app
