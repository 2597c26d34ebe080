#include "app/estimate_output.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "app/estimate_page.h"
#include "app/plot_script.h"
#include "reference/error.h"
#include "reference/stats.h"

namespace erp::app {
namespace {

using nlohmann::json;

std::string csv_value(const json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

bool failed(const json& point) { return point.contains("failed"); }

// The summary page in `dir` (written as dir.partial and moved into place when complete): the
// report and CSV, the plots of scripts/estimate_plots.py (matplotlib) and index.html, over the
// points that have results.
void write_page(const std::string& dir, const json& out, const std::vector<json>& points,
                const std::string& csv) {
  namespace fs = std::filesystem;
  std::vector<json> reports;
  for (const json& p : points) {
    if (!failed(p)) reports.push_back(p);
  }
  if (reports.empty()) return;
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

}  // namespace

std::string estimate_csv(const std::vector<json>& points) {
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
  text += ",status\n";
  for (const json& p : points) {
    for (std::size_t i = 0; i < columns.size(); ++i) {
      text += i ? "," : "";
      if (p.contains(columns[i].second)) text += csv_value(p.at(columns[i].second));
    }
    text += failed(p) ? ",failed\n" : ",ok\n";
  }
  return text;
}

void write_estimate_outputs(const EstimateOutputs& o, const std::vector<json>& points) {
  const json out = points.size() == 1 ? points[0] : json{{"points", points}};
  const std::string csv = estimate_csv(points);
  if (!o.html.empty()) write_page(o.html, out, points, csv);
  try {
    write_json(o.json, out);
    if (!o.csv.empty()) write_text(o.csv, csv);
  } catch (...) {
    std::remove(o.json.c_str());
    if (!o.html.empty()) std::filesystem::remove_all(o.html);
    throw;
  }
}

void print_estimate_summary(const EstimateOutputs& o, const std::vector<json>& points) {
  for (const json& r : points) {
    const json& d = r["design"];
    std::string line = "erp estimate: " + std::to_string(d["volume"][0].get<int>()) + "x" +
                       std::to_string(d["volume"][1].get<int>()) + "x" +
                       std::to_string(d["volume"][2].get<int>()) + ", " +
                       std::to_string(d["pes"].get<int>()) + " PE(s): ";
    if (failed(r)) {
      std::fprintf(stderr, "%sfailed (%s; see %s)\n", line.c_str(),
                   r["failed"]["reason"].get<std::string>().c_str(),
                   r["failed"]["log"].get<std::string>().c_str());
      continue;
    }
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
  std::fprintf(stderr, "erp estimate: -> %s%s%s%s%s\n", o.json.c_str(), o.csv.empty() ? "" : ", ",
               o.csv.c_str(), o.html.empty() ? "" : ", ",
               o.html.empty() ? "" : (o.html + "/index.html").c_str());
}

}  // namespace erp::app
