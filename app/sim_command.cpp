#include "app/sim_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>

#include "app/model_options.h"
#include "app/scene_options.h"
#include "host/formats_text.h"
#include "reference/error.h"
#include "reference/stats.h"
#include "reference/warp.h"
#include "tlm/simulation.h"

namespace erp::app {

void run_sim(const SimArgs& args, const char* command, const SimExtension& extension) {
  const RenderOptions options = args.model.render_options();
  const hw::Formats formats = args.model.formats();
  if (!(args.stall >= 0 && args.stall <= 1)) throw InputError("--stall must be in [0, 1]");
  if (args.threads < 0) throw InputError("--threads must be 0 (all cores) or more");
  check_image_writable(args.out);
  if (!args.baseplane.empty()) check_image_writable(args.baseplane);
  if (!args.trace.empty() &&
      (args.trace.size() < 5 || args.trace.substr(args.trace.size() - 4) != ".vcd")) {
    throw InputError("--trace '" + args.trace + "' must name a .vcd file");
  }
  const Scene scene = load_scene(args.scene.request());

  tlm_model::SimOptions sim;
  sim.pipeline.params = args.model.pipeline();
  sim.pipeline.pes = args.pes;
  if (args.fifo_depth != 0)
    sim.pipeline.fifo_depth = args.fifo_depth;
  else
    sim.pipeline.fifo_depth = static_cast<int>(sim.pipeline.params.fifo_depth_rows);
  if (args.clock_mhz != 0) sim.pipeline.params.clock_mhz = args.clock_mhz;
  if (!args.slice_load.empty()) {
    if (args.slice_load != "overlapped" && args.slice_load != "serial") {
      throw InputError("--slice-load '" + args.slice_load + "' must be overlapped or serial");
    }
    sim.pipeline.params.slice_load_overlapped = args.slice_load == "overlapped" ? 1 : 0;
  }
  sim.pipeline.stall_probability = args.stall;
  sim.pipeline.seed = args.seed;
  sim.trace_path = args.trace;
  sim.make_kernels = extension.make_kernels;
  const auto start = std::chrono::steady_clock::now();
  const bool tty = isatty(STDERR_FILENO) != 0;
  int last_decile = -1;
  sim.pipeline.progress = [&](int done, int total) {
    const double elapsed = seconds_since(start);
    if (elapsed < 3 || total <= 0) return;  // short runs stay quiet
    const int percent = std::min(100, 100 * done / total);
    if (tty) {
      const int bar = percent / 4;
      std::fprintf(stderr, "\rerp %s: [%-25.*s] %3d%% slice %d/%d, %.0f s", command, bar,
                   "#########################", percent, done, total, elapsed);
    } else if (percent / 10 != last_decile) {
      std::fprintf(stderr, "erp %s: %d%% (slice %d/%d, %.0f s)\n", command, percent, done, total,
                   elapsed);
    }
    last_decile = percent / 10;
  };
  ThreadPool pool(args.threads);
  const tlm_model::SimResult r = tlm_model::run_simulation(scene, options, formats, sim, pool);
  if (tty && last_decile >= 0) std::fprintf(stderr, "\n");

  nlohmann::json report = r.report;
  report["source"] = scene.source;
  report["method"] = args.model.method;
  report["order"] = args.model.order;
  report["shading"] = args.model.shading;
  if (extension.finish) extension.finish(r, report);
  write_frame_outputs(r.frame.frame, args.out, args.baseplane, args.report, report);
  std::fprintf(stderr,
               "erp %s: %d PE(s) at %.0f MHz: %lld cycles, %.2f frames/s, %lld samples "
               "(%.2f per cycle); %.2f s wall -> %s\n",
               command, args.pes, sim.pipeline.params.clock_mhz,
               r.report["cycles"].get<long long>(), r.report["frames_per_second"].get<double>(),
               r.counters.samples, r.report["samples_per_cycle"].get<double>(), r.wall_seconds,
               args.out.c_str());
}

void add_sim_options(CLI::App& cmd_ref, SimArgs& args_ref) {
  CLI::App* cmd = &cmd_ref;
  SimArgs* args = &args_ref;
  args->scene.add_to(*cmd);
  cmd->add_option("--pes", args->pes, "Processing elements (pipelines), 1 to 16")
      ->capture_default_str();
  cmd->add_option("--clock-mhz", args->clock_mhz,
                  "Pipeline clock (default constraints/pipeline.json)");
  cmd->add_option("--fifo-depth", args->fifo_depth,
                  "Scanline FIFO depth (default constraints/pipeline.json)");
  cmd->add_option("--slice-load", args->slice_load,
                  "overlapped (double-buffered sampler banks) or serial (each slice loaded before "
                  "it is sampled); default constraints/pipeline.json");
  cmd->add_option("--stall", args->stall, "Probability of a random PE-array stall per scanline")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of the stall generator")->capture_default_str();
  args->model.add_to(*cmd);
  cmd->add_option("--out", args->out, "Output image")->capture_default_str();
  cmd->add_option("--baseplane", args->baseplane, "Also write the baseplane image");
  cmd->add_option("--report", args->report, "Cycles, traffic, buffers and hashes as JSON");
  cmd->add_option(
      "--trace", args->trace,
      "VCD of the FIFO level, fetched slice and samples (cosim: and every RTL kernel's pins)");
  cmd->add_option("--threads", args->threads, "Threads for the host side (warp)")
      ->capture_default_str();
}

void add_sim_command(CLI::App& app) {
  auto args = std::make_shared<SimArgs>();
  CLI::App* cmd = app.add_subcommand("sim", "Run a frame through the SystemC TLM pipeline");
  add_sim_options(*cmd, *args);
  cmd->callback([args] { run_sim(*args, "sim"); });
}

}  // namespace erp::app
