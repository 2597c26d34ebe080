// erp: rendering, the golden model, phantoms and benchmarks here; the commands that simulate
// (sim, cosim), the estimate and the width search (precision) live in erp-sim beside this
// executable, which is started in this process's place, so a render does not load SystemC,
// Verilator or OpenImageIO's libraries at start-up.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstring>
#include <string>

#include "app/bench_command.h"
#include "app/cli_main.h"
#include "app/phantom_command.h"
#include "app/render_command.h"
#include "app/report_command.h"

namespace {

constexpr const char* kElsewhere[][2] = {
    {"sim", "Run frames through the structural SystemC model of the array"},
    {"cosim", "Run a frame through the kernels burst by burst, chosen ones as Verilated RTL"},
    {"estimate", "On-chip memory, DRAM and link traffic, cycles, area and clock of a design point"},
    {"precision", "Find the narrowest widths that keep the image within an error budget"}};

}  // namespace

int main(int argc, char** argv) {
  for (const auto& command : kElsewhere) {
    if (argc > 1 && std::strcmp(argv[1], command[0]) == 0) {
      const std::string helper = erp::app::sibling_executable("erp-sim");
      execv(helper.c_str(), argv);
      std::fprintf(stderr, "erp: error: cannot start %s for 'erp %s': %s\n", helper.c_str(),
                   command[0], std::strerror(errno));
      return 2;
    }
  }
  CLI::App app{"erp: ER-Perspective volume rendering, modelled for hardware"};
  app.require_subcommand(1);
  erp::app::add_render_command(app);
  erp::app::add_report_command(app);
  erp::app::add_bench_command(app);
  erp::app::add_phantom_command(app);
  // Listed for --help; run by erp-sim (above).
  for (const auto& command : kElsewhere) app.add_subcommand(command[0], command[1]);
  return erp::app::run_cli(app, argc, argv);
}
