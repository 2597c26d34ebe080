#include "app/estimate_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "app/cli_main.h"
#include "app/estimate_output.h"
#include "app/estimate_sweep.h"
#include "app/frame_progress.h"
#include "app/model_options.h"
#include "app/scene_options.h"
#include "estimate/dram_types.h"
#include "estimate/estimate.h"
#include "estimate/sram_macros.h"
#include "host/formats_text.h"
#include "reference/error.h"
#include "reference/stats.h"
#include "tlm/design_point.h"

namespace erp::app {
namespace {

using nlohmann::json;

struct EstimateArgs {
  ModelOptions model;
  SectionOptions sections;
  std::string volume_size = "256", view = "paper", eye, look_at, dram, dram_layout, liberty,
              sram_timing, sram_macros, units = "all", out, csv, html, cache_dir;
  std::vector<std::string> sweep;
  int pes = -1, slice_path = -1, dram_channels = 0, threads = 0;
  double clock_mhz = -1, fps = 30, fov = 0;
  bool check_sim = false;
  // A sweep as separate processes (app/estimate_sweep.h).
  int point = 0, jobs = 0, cpus = 0;
  bool slurm = false, no_wait = false;
  std::string sweep_dir, gather, resume, partition, time, mem;
  std::vector<std::string> slurm_args;
  double poll_s = 10, wait_timeout_s = 48 * 3600.0;
};

long long parse_whole(const std::string& text, const std::string& option) {
  std::size_t used = 0;
  long long v = 0;
  try {
    v = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) {
    throw InputError(option + " '" + text + "' is not a whole number");
  }
  return v;
}

double parse_real(const std::string& text, const std::string& option) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size())
    throw InputError(option + " '" + text + "' is not a number");
  return v;
}

// N (a cube) or X,Y,Z; in a sweep, XxYxZ.
std::array<int, 3> parse_volume(const std::string& text, const std::string& option) {
  std::vector<long long> n;
  std::string item;
  std::stringstream in(text);
  const char sep = text.find('x') != std::string::npos ? 'x' : ',';
  while (std::getline(in, item, sep)) n.push_back(parse_whole(item, option));
  if (n.size() == 1) n = {n[0], n[0], n[0]};
  if (n.size() != 3) throw InputError(option + " '" + text + "' needs N or X,Y,Z");
  std::array<int, 3> v{};
  for (int a = 0; a < 3; ++a) {
    if (n[a] < 16 || n[a] > 4096) {
      throw InputError(option + " '" + text + "': each axis must be in [16, 4096]");
    }
    v[a] = static_cast<int>(n[a]);
  }
  return v;
}

estimate::EstimateRequest base_request(const EstimateArgs& a) {
  estimate::EstimateRequest r;
  r.params = a.model.pipeline();
  a.sections.apply(r.params);
  r.formats = a.model.formats();
  r.render = a.model.render_options();
  r.volume = parse_volume(a.volume_size, "--volume-size");
  if (a.pes != -1) r.params.pes = a.pes;
  if (a.slice_path != -1) {
    if (a.slice_path < 1 || a.slice_path > 1024) {
      throw InputError("--slice-path must be in [1, 1024]");
    }
    r.params.slice_path_voxels_per_clock = a.slice_path;
  }
  if (a.clock_mhz != -1) r.params.clock_mhz = a.clock_mhz;
  r.target_fps = a.fps;
  if (!a.dram.empty()) estimate::apply_dram_type(a.dram, r.params);
  if (a.dram_channels != 0) {
    if (a.dram_channels < 1 || a.dram_channels > 64) {
      throw InputError("--dram-channels must be in [1, 64]");
    }
    r.params.dram_channels = a.dram_channels;
  }
  if (!a.dram_layout.empty()) {
    r.params.dram_layout =
        tlm_model::parse_layout(a.dram_layout) == tlm_model::DramLayout::kBricked;
  }
  const bool explicit_view = !a.eye.empty() || !a.look_at.empty() || a.fov != 0;
  if (explicit_view) {
    if (a.eye.empty() || a.look_at.empty() || a.fov == 0) {
      throw InputError("an explicit view needs --eye, --look-at and --fov together");
    }
    if (a.view != "paper") throw InputError("give --view or an explicit view, not both");
    r.view = estimate::ViewKind::kExplicit;
    r.explicit_view.eye = parse_vec3(a.eye, "--eye");
    r.explicit_view.look_at = parse_vec3(a.look_at, "--look-at");
    r.explicit_view.fov_deg = a.fov;
  } else if (a.view == "worst-case") {
    r.view = estimate::ViewKind::kWorstCase;
  } else if (a.view != "paper") {
    throw InputError("--view '" + a.view + "' must be paper or worst-case");
  }
  r.check_sim = a.check_sim;
  if (a.units != "none") {
    std::stringstream in(a.units);
    std::string unit;
    while (std::getline(in, unit, ',')) r.units.push_back(unit);
    for (const std::string& u : r.units) {
      const auto& all = estimate::all_units();
      if (u != "all" && u != "memories" && std::find(all.begin(), all.end(), u) == all.end()) {
        std::string known;
        for (const std::string& k : all) known += (known.empty() ? "" : ", ") + k;
        throw InputError("--units: '" + u + "' is not a unit (all, none, memories or some of " +
                         known + ")");
      }
    }
  }
  r.synthesis = estimate::default_setup();
  if (!a.liberty.empty()) r.synthesis.liberty = a.liberty;
  if (!r.units.empty() && !std::ifstream(r.synthesis.liberty)) {
    throw InputError("--liberty '" + r.synthesis.liberty + "' cannot be read");
  }
  if (!a.sram_timing.empty()) r.synthesis.sram_timing = a.sram_timing;
  if (!r.units.empty() && !std::ifstream(r.synthesis.sram_timing)) {
    throw InputError("--sram-timing '" + r.synthesis.sram_timing + "' cannot be read");
  }
  if (!a.cache_dir.empty()) r.synthesis.cache_dir = a.cache_dir;
  if (!a.sram_macros.empty()) {
    r.sram_model = a.sram_macros;
    if (!r.units.empty()) estimate::read_sram_model(r.sram_model);  // a bad file fails first
  }
  r.sram_um2_per_bit = r.params.sram_um2_per_bit;
  r.sram_density_source = "constraints/pipeline.json sram_um2_per_bit";
  return r;
}

// A sweep's axes: NAME=V1,V2,... over volume, pes, slice_path, clock_mhz, fps or a format.
using Axis = std::pair<std::string, std::vector<std::string>>;
std::vector<Axis> parse_sweep(const std::vector<std::string>& items) {
  std::vector<Axis> axes;
  for (const std::string& item : items) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size()) {
      throw InputError("--sweep '" + item + "': expected NAME=V1,V2,...");
    }
    Axis axis{item.substr(0, eq), {}};
    std::stringstream in(item.substr(eq + 1));
    std::string v;
    while (std::getline(in, v, ',')) axis.second.push_back(v);
    axes.push_back(axis);
  }
  return axes;
}

void apply_axis(const std::string& name, const std::string& value, estimate::EstimateRequest& r) {
  const std::string option = "--sweep " + name;
  if (name == "volume") {
    r.volume = parse_volume(value, option);
  } else if (name == "pes") {
    r.params.pes = static_cast<double>(parse_whole(value, option));
  } else if (name == "slice_path") {
    r.params.slice_path_voxels_per_clock = static_cast<double>(parse_whole(value, option));
  } else if (name == "clock_mhz") {
    r.params.clock_mhz = parse_real(value, option);
  } else if (name == "fps") {
    r.target_fps = parse_real(value, option);
  } else {
    r.formats = host::parse_format_overrides(name + "=" + value, r.formats);
  }
}

// Every point of the sweep, checked before the first one runs, with its label.
std::vector<std::pair<estimate::EstimateRequest, std::string>> expand(const EstimateArgs& a) {
  const estimate::EstimateRequest base = base_request(a);
  estimate::check_request(base);
  std::vector<std::pair<estimate::EstimateRequest, std::string>> points{{base, ""}};
  for (const Axis& axis : parse_sweep(a.sweep)) {
    std::vector<std::pair<estimate::EstimateRequest, std::string>> next;
    for (const auto& [p, label] : points) {
      for (const std::string& v : axis.second) {
        estimate::EstimateRequest q = p;
        apply_axis(axis.first, v, q);
        estimate::check_request(q);
        next.emplace_back(q, (label.empty() ? "" : label + ", ") + axis.first + "=" + v);
      }
    }
    points = next;
  }
  return points;
}

json run_point(estimate::EstimateRequest r, std::size_t index, std::size_t count, int threads) {
  FrameProgress progress("estimate");
  const std::string label = count > 1
                                ? "point " + std::to_string(index + 1) + "/" + std::to_string(count)
                                : std::string("design point");
  r.progress = [&](const std::string& stage, int done, int total) {
    progress.update(done, total, label + ", " + stage);
  };
  r.synthesis.progress = [](const std::string& line) {
    std::fprintf(stderr, "erp estimate: %s\n", line.c_str());
  };
  r.threads = threads;
  return estimate::run_estimate(r);
}

SweepRun sweep_run(const EstimateArgs& a) {
  SweepRun run;
  run.slurm = a.slurm;
  run.jobs = a.jobs;
  run.wait = !a.no_wait;
  run.slurm_options = {a.partition, a.time, a.mem, a.cpus, a.slurm_args};
  run.poll_s = a.poll_s;
  run.wait_timeout_s = a.wait_timeout_s;
  return run;
}

void check_driver_options(const EstimateArgs& a) {
  if (a.jobs < 0 || a.jobs > 1024) throw InputError("--jobs must be in [1, 1024]");
  if (a.cpus < 0 || a.cpus > 1024) throw InputError("--cpus must be in [1, 1024]");
  if (!(a.poll_s >= 0.1 && a.poll_s <= 3600)) throw InputError("--poll must be in [0.1, 3600] s");
  if (!(a.wait_timeout_s > 0)) throw InputError("--wait-timeout must be above 0 s");
  if (a.slurm && a.jobs > 0) throw InputError("give --slurm or --jobs N, not both");
  if (a.no_wait && !a.slurm) throw InputError("--no-wait needs --slurm");
  const bool slurm_options = !a.partition.empty() || !a.time.empty() || !a.mem.empty() ||
                             a.cpus > 0 || !a.slurm_args.empty();
  if (slurm_options && !a.slurm && a.resume.empty()) {
    throw InputError("--partition, --time, --mem, --cpus and --slurm-arg need --slurm");
  }
  if ((!a.gather.empty() || !a.resume.empty()) && !a.sweep.empty()) {
    throw InputError("--gather and --resume take the sweep their folder holds; give no --sweep");
  }
  if (!a.gather.empty() && !a.resume.empty()) throw InputError("give --gather or --resume");
  if (a.point != 0 && (a.slurm || a.jobs > 0)) {
    throw InputError("--point runs one point here; give it without --slurm or --jobs");
  }
}

void run(const EstimateArgs& a) {
  check_driver_options(a);
  if (!a.gather.empty()) return gather_sweep(a.gather);
  if (!a.resume.empty()) return resume_sweep(a.resume, sweep_run(a));
  if (a.out.empty()) throw InputError("--out FILE.json is required");
  if (a.threads < 0) throw InputError("--threads must be 0 (all cores) or more");
  const auto points = expand(a);
  if (a.point != 0) {
    if (a.point < 1 || a.point > static_cast<int>(points.size())) {
      throw InputError("--point " + std::to_string(a.point) + ": the sweep has " +
                       std::to_string(points.size()) + " point(s), 1 to " +
                       std::to_string(points.size()));
    }
    const std::size_t k = static_cast<std::size_t>(a.point) - 1;
    write_json(a.out, run_point(points[k].first, k, points.size(), a.threads));
    return;
  }
  if (a.slurm || a.jobs > 0) {
    std::vector<SweepPoint> sweep;
    for (const auto& [request, label] : points) {
      sweep.push_back({label.empty() ? "design point" : label, estimate::design_of(request)});
    }
    SweepRun run = sweep_run(a);
    run.folder = !a.sweep_dir.empty() ? a.sweep_dir
                 : a.out.size() > 5 && a.out.compare(a.out.size() - 5, 5, ".json") == 0
                     ? a.out.substr(0, a.out.size() - 5) + ".sweep"
                     : a.out + ".sweep";
    // The points' own command line: this one's, less what sets up the sweep.
    const std::vector<std::string>& argv = command_line();
    const auto estimate_word = std::find(argv.begin(), argv.end(), "estimate");
    std::vector<std::string> task_args =
        point_arguments(std::vector<std::string>(estimate_word + 1, argv.end()));
    const bool threads_given =
        std::any_of(task_args.begin(), task_args.end(),
                    [](const std::string& t) { return t.rfind("--threads", 0) == 0; });
    if (a.slurm && a.cpus > 0 && !threads_given) {
      task_args.push_back("--threads");
      task_args.push_back(std::to_string(a.cpus));
    }
    const std::string executable = self_executable();
    if (executable.empty()) throw InputError("cannot read this executable's path (/proc/self/exe)");
    run_sweep(sweep, executable, task_args, {a.out, a.csv, a.html}, run);
    return;
  }
  std::vector<json> reports;
  for (std::size_t i = 0; i < points.size(); ++i) {
    reports.push_back(run_point(points[i].first, i, points.size(), a.threads));
  }
  const EstimateOutputs outputs{a.out, a.csv, a.html};
  write_estimate_outputs(outputs, reports);
  print_estimate_summary(outputs, reports);
}

}  // namespace

void add_estimate_command(CLI::App& app) {
  auto a = std::make_shared<EstimateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "estimate",
      "On-chip memory, DRAM and link traffic, cycles, area and clock of a design point");
  a->model.add_to(*cmd);
  a->sections.add_to(*cmd);
  cmd->add_option("--volume-size", a->volume_size, "N (a cube) or X,Y,Z, each in [16, 4096]")
      ->capture_default_str();
  cmd->add_option("--pes", a->pes, "Processing elements P, 1 to 32 (default constraints/)");
  cmd->add_option("--slice-path", a->slice_path, "W, voxels per clock into the distributor");
  cmd->add_option("--clock-mhz", a->clock_mhz, "Clock (default constraints/pipeline.json)");
  cmd->add_option("--fps", a->fps, "Target frame rate: DRAM bandwidth and channels it needs")
      ->capture_default_str();
  cmd->add_option("--dram", a->dram, "ddr4-2400, ddr4-3200, lpddr4-4266 or hbm2 (per channel)");
  cmd->add_option("--dram-channels", a->dram_channels, "DRAM channels (default constraints/)");
  cmd->add_option("--dram-layout", a->dram_layout, "linear or bricked");
  cmd->add_option("--liberty", a->liberty, "Standard-cell library (default osu018, 180 nm)");
  cmd->add_option("--sram-macros", a->sram_macros,
                  "The macro model each RTL memory is priced with, by its ports (default "
                  "constraints/sram.json, 180 nm)");
  cmd->add_option("--sram-timing", a->sram_timing,
                  "The SRAM macros' pin timing, a liberty of the cells of "
                  "constraints/sram_timing.lib (default: that file, 180 nm)");
  cmd->add_option("--units", a->units,
                  "RTL units to synthesise: all (the design's area and clock), none, memories (the "
                  "RTL's memories priced by port, no logic synthesised), or a list")
      ->capture_default_str();
  cmd->add_option("--view", a->view,
                  "paper, or worst-case (an orbit, the eyes beyond +-y and the 8 corners)")
      ->capture_default_str();
  cmd->add_option("--eye", a->eye, "An explicit view's eye X,Y,Z (voxels)");
  cmd->add_option("--look-at", a->look_at, "An explicit view's look-at point X,Y,Z");
  cmd->add_option("--fov", a->fov, "An explicit view's vertical field of view, degrees");
  cmd->add_flag("--check-sim", a->check_sim,
                "Also run the model on the checker phantom and report its cycles beside the "
                "estimate's");
  cmd->add_option("--sweep", a->sweep,
                  "NAME=V1,V2,... over volume (N or XxYxZ), pes, slice_path, clock_mhz, fps or "
                  "a format width; every combination")
      ->expected(1, -1);
  cmd->add_option("--out", a->out, "The report (ARCHITECTURE.md's schema) as JSON");
  cmd->add_option("--csv", a->csv, "One row per design point");
  cmd->add_option("--html", a->html,
                  "A summary page in this folder: the first design point, a comparison with "
                  "VolumePro 500 and EM-Cube, the plots (matplotlib) and every point");
  cmd->add_option("--cache-dir", a->cache_dir, "Synthesis cache (default ~/.cache/erp)");
  cmd->add_option("--threads", a->threads, "Threads for the host side")->capture_default_str();
  cmd->add_option("--point", a->point,
                  "Run only point I (1 to the sweep's points, in its order) and write its report "
                  "to --out: what each process of a distributed sweep runs");
  cmd->add_option("--jobs", a->jobs,
                  "Run the sweep's points as N local processes at a time (files as --slurm's)");
  cmd->add_flag("--slurm", a->slurm,
                "Run each point as a task of one Slurm job array (sbatch), wait, and gather the "
                "same report, CSV and page as a local sweep");
  cmd->add_flag("--no-wait", a->no_wait, "With --slurm: return once submitted (--gather later)");
  cmd->add_option("--sweep-dir", a->sweep_dir,
                  "The distributed sweep's folder: its job script, points/NNNN.json, logs "
                  "(default: --out without .json, plus .sweep)");
  cmd->add_option("--gather", a->gather,
                  "Gather the distributed sweep in this folder into the outputs it names");
  cmd->add_option("--resume", a->resume,
                  "Run again the points of the sweep in this folder that have no result, then "
                  "gather");
  cmd->add_option("--partition", a->partition, "sbatch --partition");
  cmd->add_option("--time", a->time, "sbatch --time, a task's limit (e.g. 2:00:00)");
  cmd->add_option("--mem", a->mem, "sbatch --mem, a task's memory (e.g. 8G)");
  cmd->add_option("--cpus", a->cpus, "sbatch --cpus-per-task, and each point's --threads");
  cmd->add_option("--slurm-arg", a->slurm_args,
                  "Another sbatch option, as it is (repeat it; --slurm-arg=--qos=high)");
  cmd->add_option("--poll", a->poll_s, "Seconds between looks at the Slurm queue")
      ->capture_default_str();
  cmd->add_option("--wait-timeout", a->wait_timeout_s,
                  "Give up waiting for the sweep after this many seconds (gather it later)")
      ->capture_default_str();
  cmd->callback([a] { run(*a); });
}

}  // namespace erp::app
