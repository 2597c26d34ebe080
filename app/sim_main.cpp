// erp-sim: the erp commands that simulate (sim, cosim), estimate a design point (estimate) or
// search widths (precision); erp starts it in its place for those, so its arguments are erp's.
#include <CLI/CLI.hpp>

#include "app/cli_main.h"
#include "app/cosim_command.h"
#include "app/estimate_command.h"
#include "app/precision_command.h"
#include "app/sim_command.h"

int main(int argc, char** argv) {
  CLI::App app{"erp: ER-Perspective volume rendering, modelled for hardware"};
  app.name("erp");
  app.require_subcommand(1);
  erp::app::add_precision_command(app);
  erp::app::add_sim_command(app);
  erp::app::add_cosim_command(app);
  erp::app::add_estimate_command(app);
  return erp::app::run_cli(app, argc, argv);
}
