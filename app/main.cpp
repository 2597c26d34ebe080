#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "app/bench_command.h"
#include "app/cosim_command.h"
#include "app/phantom_command.h"
#include "app/precision_command.h"
#include "app/render_command.h"
#include "app/sim_command.h"
#include "reference/error.h"

namespace {

std::string one_line(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"erp: ER-Perspective volume rendering, modelled for hardware"};
  app.require_subcommand(1);
  erp::app::add_render_command(app);
  erp::app::add_bench_command(app);
  erp::app::add_phantom_command(app);
  erp::app::add_precision_command(app);
  erp::app::add_sim_command(app);
  erp::app::add_cosim_command(app);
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
