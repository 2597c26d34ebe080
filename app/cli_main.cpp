#include "app/cli_main.h"

#include <exception>
#include <iostream>
#include <string>

#include "reference/error.h"

namespace erp::app {
namespace {

std::string one_line(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace

int run_cli(CLI::App& app, int argc, char** argv) {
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
