#include "app/estimate_command.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "app/estimate_page.h"
#include "app/frame_progress.h"
#include "app/model_options.h"
#include "app/plot_script.h"
#include "app/scene_options.h"
#include "estimate/dram_types.h"
#include "estimate/estimate.h"
#include "host/formats_text.h"
#include "reference/error.h"
#include "reference/stats.h"
#include "tlm/design_point.h"

namespace erp::app {
namespace {

using nlohmann::json;

struct EstimateArgs {
  ModelOptions model;
  std::string volume_size = "256", view = "paper", eye, look_at, dram, dram_layout, liberty,
              sram_timing, units = "all", out, csv, html, cache_dir;
  std::vector<std::string> sweep;
  int pes = -1, slice_path = -1, dram_channels = 0, threads = 0;
  double clock_mhz = -1, fps = 30, fov = 0;
  bool check_sim = false;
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
      if (u != "all" && std::find(all.begin(), all.end(), u) == all.end()) {
        std::string known;
        for (const std::string& k : all) known += (known.empty() ? "" : ", ") + k;
        throw InputError("--units: '" + u + "' is not a unit (all, none or some of " + known + ")");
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

std::string csv_value(const json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

// One CSV row per design point, the columns the plots read.
std::string to_csv(const std::vector<json>& points) {
  const std::vector<std::pair<std::string, json::json_pointer>> columns = {
      {"volume_x", json::json_pointer("/design/volume/0")},
      {"volume_y", json::json_pointer("/design/volume/1")},
      {"volume_z", json::json_pointer("/design/volume/2")},
      {"pes", json::json_pointer("/design/pes")},
      {"slice_path", json::json_pointer("/design/slice_path_voxels_per_clock")},
      {"clock_mhz", json::json_pointer("/design/clock_mhz")},
      {"target_fps", json::json_pointer("/design/target_fps")},
      {"alpha_bits", json::json_pointer("/design/formats/alpha_bits")},
      {"accum_bits", json::json_pointer("/design/formats/accum_bits")},
      {"voxel_bits", json::json_pointer("/design/formats/voxel_bits")},
      {"cycles", json::json_pointer("/frame/cycles")},
      {"fps", json::json_pointer("/frame/fps")},
      {"bound", json::json_pointer("/frame/bound")},
      {"memory_bits_total", json::json_pointer("/memory_bits_total")},
      {"dram_bytes_per_frame", json::json_pointer("/dram/bytes_per_frame")},
      {"dram_gbytes_per_s_needed", json::json_pointer("/dram/gbytes_per_s_needed")},
      {"dram_channels_needed", json::json_pointer("/dram/channels_needed")},
      {"link_max_words_per_cycle", json::json_pointer("/links/max_words_per_cycle")},
      {"logic_um2", json::json_pointer("/area/logic_um2")},
      {"sram_um2", json::json_pointer("/area/sram_um2")},
      {"total_um2", json::json_pointer("/area/total_um2")},
      {"compositor_um2", json::json_pointer("/area/kernels/compositor/logic_um2")},
      {"kernels_logic_um2", json::json_pointer("/area/kernels_logic_um2")},
      {"fmax_mhz", json::json_pointer("/clock/fmax_mhz")},
      {"closes", json::json_pointer("/clock/closes")}};
  std::string text;
  for (std::size_t i = 0; i < columns.size(); ++i) text += (i ? "," : "") + columns[i].first;
  text += "\n";
  for (const json& p : points) {
    for (std::size_t i = 0; i < columns.size(); ++i) {
      text += i ? "," : "";
      if (p.contains(columns[i].second)) text += csv_value(p.at(columns[i].second));
    }
    text += "\n";
  }
  return text;
}

// The summary page in `dir` (written as dir.partial and moved into place when complete): the
// report and CSV, the plots of scripts/estimate_plots.py (matplotlib) and index.html.
void write_page(const std::string& dir, const json& out, const std::vector<json>& reports,
                const std::string& csv) {
  namespace fs = std::filesystem;
  const std::string partial = dir + ".partial";
  fs::remove_all(partial);
  std::error_code ec;
  if (!fs::create_directories(partial, ec)) {
    throw InputError("cannot create the page folder '" + partial + "'");
  }
  try {
    write_json(partial + "/estimate.json", out);
    write_text(partial + "/estimate.csv", csv);
    run_plot_script("estimate_plots.py", {partial}, partial);
    std::ifstream plots_file(partial + "/plots.json");
    const json plots = json::parse(plots_file);
    write_text(partial + "/index.html", estimate_page(reports, plots));
    fs::remove_all(dir);
    fs::rename(partial, dir);
  } catch (...) {
    fs::remove_all(partial);
    throw;
  }
}

void run(const EstimateArgs& a) {
  if (a.out.empty()) throw InputError("--out FILE.json is required");
  if (a.threads < 0) throw InputError("--threads must be 0 (all cores) or more");
  const estimate::EstimateRequest base = base_request(a);
  estimate::check_request(base);
  // Every point of the sweep is checked before the first one runs.
  std::vector<estimate::EstimateRequest> points{base};
  for (const Axis& axis : parse_sweep(a.sweep)) {
    std::vector<estimate::EstimateRequest> next;
    for (const estimate::EstimateRequest& p : points) {
      for (const std::string& v : axis.second) {
        estimate::EstimateRequest q = p;
        apply_axis(axis.first, v, q);
        estimate::check_request(q);
        next.push_back(q);
      }
    }
    points = next;
  }
  std::vector<json> reports;
  for (std::size_t i = 0; i < points.size(); ++i) {
    estimate::EstimateRequest& r = points[i];
    FrameProgress progress("estimate");
    const std::string label =
        points.size() > 1 ? "point " + std::to_string(i + 1) + "/" + std::to_string(points.size())
                          : std::string("design point");
    r.progress = [&](const std::string& stage, int done, int total) {
      progress.update(done, total, label + ", " + stage);
    };
    r.synthesis.progress = [](const std::string& line) {
      std::fprintf(stderr, "erp estimate: %s\n", line.c_str());
    };
    r.threads = a.threads;
    reports.push_back(estimate::run_estimate(r));
  }
  const json out = points.size() == 1 ? reports[0] : json{{"points", reports}};
  const std::string csv = to_csv(reports);
  // Every file or none: the page first (it may fail on a missing matplotlib), then the rest.
  if (!a.html.empty()) write_page(a.html, out, reports, csv);
  try {
    write_json(a.out, out);
    if (!a.csv.empty()) write_text(a.csv, csv);
  } catch (...) {
    std::remove(a.out.c_str());
    if (!a.html.empty()) std::filesystem::remove_all(a.html);
    throw;
  }
  for (const json& r : reports) {
    const json& d = r["design"];
    std::string line = "erp estimate: " + std::to_string(d["volume"][0].get<int>()) + "x" +
                       std::to_string(d["volume"][1].get<int>()) + "x" +
                       std::to_string(d["volume"][2].get<int>()) + ", " +
                       std::to_string(d["pes"].get<int>()) + " PE(s): ";
    char text[256];
    std::snprintf(text, sizeof text, "%.1f Mbit on chip",
                  r["memory_bits_total"].get<double>() / 1e6);
    line += text;
    if (r["frame"].is_null()) line += ", cycles and traffic not simulated (above 2^30 voxels)";
    if (!r["frame"].is_null()) {
      std::snprintf(text, sizeof text, ", %lld cycles, %.1f frames/s at %.0f MHz (%s bound)",
                    r["frame"]["cycles"].get<long long>(), r["frame"]["fps"].get<double>(),
                    d["clock_mhz"].get<double>(), r["frame"]["bound"].get<std::string>().c_str());
      line += text;
    }
    if (r.contains("area") && !r["area"]["total_um2"].is_null()) {
      std::snprintf(text, sizeof text, ", %.1f mm^2", r["area"]["total_um2"].get<double>() / 1e6);
      line += text;
    }
    if (r.contains("clock")) {
      std::snprintf(text, sizeof text, ", fmax %.0f MHz (%s)", r["clock"]["fmax_mhz"].get<double>(),
                    r["clock"]["closes"].get<bool>() ? "closes" : "does not close");
      line += text;
    }
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fprintf(stderr, "erp estimate: -> %s%s%s%s%s\n", a.out.c_str(), a.csv.empty() ? "" : ", ",
               a.csv.c_str(), a.html.empty() ? "" : ", ",
               a.html.empty() ? "" : (a.html + "/index.html").c_str());
}

}  // namespace

void add_estimate_command(CLI::App& app) {
  auto a = std::make_shared<EstimateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "estimate",
      "On-chip memory, DRAM and link traffic, cycles, area and clock of a design point");
  a->model.add_to(*cmd);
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
  cmd->add_option("--sram-timing", a->sram_timing,
                  "The SRAM macros' pin timing, a liberty of the cells of "
                  "constraints/sram_timing.lib (default: that file, 180 nm)");
  cmd->add_option("--units", a->units,
                  "RTL units to synthesise: all (the design's area and clock), none, or a list")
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
  cmd->add_option("--out", a->out, "The report (ARCHITECTURE.md's schema) as JSON")->required();
  cmd->add_option("--csv", a->csv, "One row per design point");
  cmd->add_option("--html", a->html,
                  "A summary page in this folder: the first design point, a comparison with "
                  "VolumePro 500 and EM-Cube, the plots (matplotlib) and every point");
  cmd->add_option("--cache-dir", a->cache_dir, "Synthesis cache (default ~/.cache/erp)");
  cmd->add_option("--threads", a->threads, "Threads for the host side")->capture_default_str();
  cmd->callback([a] { run(*a); });
}

}  // namespace erp::app
