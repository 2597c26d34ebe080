#include "app/sim_command.h"

#include <cstdio>
#include <memory>
#include <sstream>

#include "app/frame_progress.h"
#include "app/model_options.h"
#include "app/scene_options.h"
#include "reference/error.h"
#include "reference/image.h"
#include "tlm/simulation.h"

namespace erp::app {
namespace {

struct SimArgs {
  SceneOptions scene;
  ModelOptions model;
  SectionOptions sections;
  std::string out = "erp_sim.png", baseplane, report, trace, dram_layout, banks, fault, capacity;
  int pes = -1, fifo_depth = 0, slice_path = -1, orbit = 1, threads = 0;
  double clock_mhz = 0, stall = 0, fps = 0;
  unsigned long long seed = 1;
  std::vector<double> elevations;
};

// "name=bits[,name=bits...]" for --capacity.
std::map<std::string, long long> parse_capacities(const std::string& text) {
  std::map<std::string, long long> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto eq = item.find('=');
    long long bits = -1;
    std::size_t used = 0;
    try {
      if (eq != std::string::npos) bits = std::stoll(item.substr(eq + 1), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (eq == std::string::npos || used == 0 || used != item.size() - eq - 1 || bits < 0) {
      throw InputError("--capacity '" + item + "': expected STRUCTURE=BITS");
    }
    out[item.substr(0, eq)] = bits;
  }
  return out;
}

tlm_model::FaultPlan::Kind parse_fault(const std::string& name) {
  using Kind = tlm_model::FaultPlan::Kind;
  if (name.empty()) return Kind::kNone;
  if (name == "link") return Kind::kLink;
  if (name == "bank") return Kind::kBank;
  if (name == "owner") return Kind::kOwner;
  throw InputError("--inject-fault '" + name + "' must be link, bank or owner");
}

// With an orbit, frame n's file: the name with _NNN before its extension.
std::string frame_file(const std::string& path, int n, int frames) {
  if (frames <= 1 || path.empty()) return path;
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  const std::size_t at =
      dot == std::string::npos || (slash != std::string::npos && dot < slash) ? path.size() : dot;
  char number[16];
  std::snprintf(number, sizeof number, "_%03d", n);
  return path.substr(0, at) + number + path.substr(at);
}

void run_sim(const SimArgs& args) {
  const RenderOptions options = args.model.render_options();
  const hw::Formats formats = args.model.formats();
  if (args.threads < 0) throw InputError("--threads must be 0 (all cores) or more");
  check_image_writable(args.out);
  if (!args.baseplane.empty()) check_image_writable(args.baseplane);
  if (!args.trace.empty() &&
      (args.trace.size() < 5 || args.trace.substr(args.trace.size() - 4) != ".vcd")) {
    throw InputError("--trace '" + args.trace + "' must name a .vcd file");
  }
  tlm_model::SimOptions sim;
  hw::PipelineParams& p = sim.params;
  p = args.model.pipeline();
  args.sections.apply(p);
  if (args.pes != -1) {
    if (args.pes < 1 || args.pes > p.max_pes) {
      throw InputError("--pes must be in [1, " + std::to_string(static_cast<int>(p.max_pes)) + "]");
    }
    p.pes = args.pes;
  }
  if (args.clock_mhz != 0) {
    if (!(args.clock_mhz > 0 && args.clock_mhz <= 10000)) {
      throw InputError("--clock-mhz must be in (0, 10000]");
    }
    p.clock_mhz = args.clock_mhz;
  }
  if (args.fifo_depth != 0) {
    if (args.fifo_depth < 1 || args.fifo_depth > 4096)
      throw InputError("--fifo-depth must be in [1, 4096]");
    p.fifo_depth_rows = args.fifo_depth;
  }
  if (args.slice_path >= 0) {
    if (args.slice_path < 1 || args.slice_path > 1024)
      throw InputError("--slice-path must be in [1, 1024]");
    p.slice_path_voxels_per_clock = args.slice_path;
  }
  if (!args.dram_layout.empty()) {
    p.dram_layout = tlm_model::parse_layout(args.dram_layout) == tlm_model::DramLayout::kBricked;
  }
  if (!args.banks.empty()) {
    if (args.banks != "single" && args.banks != "double") {
      throw InputError("--banks '" + args.banks + "' must be single or double");
    }
    p.banks_double = args.banks == "double";
  }
  sim.orbit = args.orbit;
  sim.elevations_deg = args.elevations;
  sim.target_fps = args.fps;
  sim.stall_probability = args.stall;
  sim.seed = args.seed;
  sim.fault = parse_fault(args.fault);
  sim.capacity_bits = parse_capacities(args.capacity);
  sim.trace_path = args.trace;
  const Scene scene = args.scene.load();
  FrameProgress progress("sim");
  sim.progress = [&](int frame, int frames, int slice, int slices) {
    progress.update(static_cast<long long>(frame) * slices + slice,
                    static_cast<long long>(frames) * slices,
                    "frame " + std::to_string(frame + 1) + "/" + std::to_string(frames));
  };
  ThreadPool pool(args.threads);
  const tlm_model::SimResult r = tlm_model::run_simulation(scene, options, formats, sim, pool);

  nlohmann::json report = r.report;
  report["source"] = scene.source;
  report["method"] = args.model.method;
  report["order"] = args.model.order;
  report["shading"] = args.model.shading;
  const int frames = static_cast<int>(r.frames.size());
  std::vector<std::string> written;
  try {
    for (int n = 0; n < frames; ++n) {
      const bool last = n + 1 == frames;
      const std::string image = frame_file(args.out, n, frames);
      const std::string base = frame_file(args.baseplane, n, frames);
      write_frame_outputs(r.frames[n].frame.frame, image, base, last ? args.report : "", report);
      written.push_back(image);
      if (!base.empty()) written.push_back(base);
    }
  } catch (...) {
    for (const std::string& w : written) std::remove(w.c_str());  // all frames or none
    throw;
  }
  const nlohmann::json& f = report["frame"];
  const std::string strips =
      r.design.sections > 1 ? ", " + std::to_string(r.design.sections) + " strips" : "";
  std::fprintf(stderr,
               "erp sim: %d PE(s) at %.0f MHz, W %d, %s banks, %s DRAM%s: %lld cycles, %.2f "
               "frames/s (%s bound), %lld samples (%.2f per cycle); %.2f s wall -> %s\n",
               r.design.pes, r.design.clock_mhz, r.design.slice_path,
               r.design.double_banks ? "double" : "single", tlm_model::layout_name(r.design.layout),
               strips.c_str(), f["cycles"].get<long long>(), f["fps"].get<double>(),
               f["bound"].get<std::string>().c_str(), f["samples"].get<long long>(),
               f["samples_per_cycle"].get<double>(), r.wall_seconds, args.out.c_str());
  // What an architect reads first: on-chip memory, DRAM and the ring (the report has the rest).
  double memory_bits = 0, largest_bits = 0;
  std::string largest;
  for (const auto& [structure, m] : report["memory"].items()) {
    const double bits = m["bits_total"].get<double>();
    memory_bits += bits;
    if (bits > largest_bits) largest_bits = bits, largest = structure;
  }
  const nlohmann::json& dram = report["dram"];
  const nlohmann::json& links = report["links"];
  long long ring_words = 0;
  for (const auto& words : links["words_per_frame"]) ring_words += words.get<long long>();
  std::fprintf(stderr,
               "erp sim: on chip %.1f Mbit (%s %.1f); DRAM %.1f MB a frame, %.2f GB/s; ring %.1f M "
               "words a frame, busiest link %.2f words a cycle%s\n",
               memory_bits / 1e6, largest.c_str(), largest_bits / 1e6,
               dram["bytes_per_frame"].get<double>() / 1e6, dram["gbytes_per_s"].get<double>(),
               ring_words / 1e6, links["max_words_per_cycle"].get<double>(),
               frames > 1 ? " (the worst frame)" : "");
}

}  // namespace

void add_sim_command(CLI::App& app) {
  auto args = std::make_shared<SimArgs>();
  CLI::App* cmd = app.add_subcommand("sim", "Run frames through the structural SystemC model");
  args->scene.add_to(*cmd);
  args->model.add_to(*cmd);
  args->sections.add_to(*cmd);
  cmd->add_option("--pes", args->pes, "Processing elements P (default constraints/pipeline.json)");
  cmd->add_option("--clock-mhz", args->clock_mhz, "Clock (default constraints/pipeline.json)");
  cmd->add_option("--slice-path", args->slice_path,
                  "W, voxels per clock from the slice fetcher into the distributor (default P)");
  cmd->add_option("--dram-layout", args->dram_layout,
                  "linear or bricked (default constraints/pipeline.json)");
  cmd->add_option("--banks", args->banks,
                  "double (loading the next slice overlaps compute) or single column banks");
  cmd->add_option("--fifo-depth", args->fifo_depth,
                  "Scanline bursts each FIFO between a PE's stages holds");
  cmd->add_option("--fps", args->fps, "A target frame rate: the DRAM bandwidth it needs");
  cmd->add_option("--orbit", args->orbit,
                  "Frames with the eye turning a full circle about the look-at point, round the "
                  "up axis; images get _NNN before their extension")
      ->capture_default_str();
  cmd->add_option("--elevations", args->elevations,
                  "The view, or the whole orbit, at each of these elevations instead (degrees, "
                  "the eye raised towards up, each in (-90, 90)): DEG,...")
      ->delimiter(',');
  cmd->add_option("--stall", args->stall,
                  "Probability that a compositor stalls on a scanline burst (back-pressure)")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of the stalls")->capture_default_str();
  cmd->add_option("--inject-fault", args->fault,
                  "Verification aid: link (one word altered on a link), bank (one column-bank bit "
                  "flips) or owner (one migration goes to the wrong neighbour)");
  cmd->add_option("--capacity", args->capacity,
                  "STRUCTURE=BITS[,...]: override a structure's capacity per instance (a design "
                  "exploration and a test of the capacity check)");
  cmd->add_option("--out", args->out, "Output image")->capture_default_str();
  cmd->add_option("--baseplane", args->baseplane, "Also write the baseplane image");
  cmd->add_option("--report", args->report, "The report (ARCHITECTURE.md's schema) as JSON");
  cmd->add_option("--trace", args->trace, "VCD of the slice and samples over time");
  cmd->add_option("--threads", args->threads, "Threads for the host side (warp)")
      ->capture_default_str();
  cmd->callback([args] { run_sim(*args); });
}

}  // namespace erp::app
