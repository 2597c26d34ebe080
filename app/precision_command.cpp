#include "app/precision_command.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/model_options.h"
#include "app/plot_script.h"
#include "app/scene_options.h"
#include "host/formats_text.h"
#include "host/precision_search.h"
#include "reference/error.h"
#include "reference/stats.h"

namespace erp::app {
namespace {

struct PrecisionArgs {
  SceneOptions scene;
  double psnr = 45;
  int max_err = 3;
  ModelOptions model;
  std::string formats, out = "erp_precision";
  int threads = 0;
};

nlohmann::json evaluation_json(const host::Evaluation& e) {
  return {{"formats", host::formats_json(e.formats)},
          {"psnr_db", std::isfinite(e.psnr_db) ? e.psnr_db : 999.0},
          {"max_abs", e.max_abs},
          {"meets", e.meets}};
}

void run_precision(const PrecisionArgs& args) {
  if (!(args.psnr > 0 && args.psnr < 200)) throw InputError("--psnr must be in (0, 200) dB");
  if (args.max_err < 0 || args.max_err > 255) throw InputError("--max-err must be in [0, 255]");
  if (!args.model.bits.empty()) throw InputError("--bits does not apply to erp precision");
  const RenderOptions options = args.model.render_options();
  std::vector<std::string> names;
  std::stringstream list(args.formats);
  for (std::string item; std::getline(list, item, ',');) {
    if (!item.empty()) names.push_back(item);
  }
  host::parse_format_overrides("", hw::kDefaultFormats);  // defaults themselves valid
  const std::string png = args.out + ".png";
  check_image_writable(png);
  SceneOptions scene_options = args.scene;
  if (scene_options.volume.empty() && scene_options.phantom.empty())
    scene_options.phantom = "checker:128";
  if (scene_options.size == "512x512") scene_options.size = "256x256";
  const Scene scene = scene_options.load();
  ThreadPool pool(args.threads);
  const host::Budget budget{args.psnr, args.max_err};
  const host::PrecisionReport report = host::search_precision(
      scene, options, budget, names, pool,
      [tty = isatty(STDERR_FILENO) != 0, last = std::string()](const std::string& what, int done,
                                                               int total) mutable {
        // On a terminal one line updates in place; in a log, one line per format or phase.
        const std::string phase = what.substr(0, what.find(' '));
        if (tty) {
          std::fprintf(stderr, "\rerp precision: %3d/%d %-40s", done, total, what.c_str());
        } else if (phase != last) {
          std::fprintf(stderr, "erp precision: %3d/%d %s\n", done, total, what.c_str());
        }
        last = phase;
        std::fflush(stderr);
      });
  if (isatty(STDERR_FILENO)) std::fprintf(stderr, "\n");

  std::ostringstream csv;
  csv << "format,bits,psnr_db,max_abs,meets\n";
  nlohmann::json sweep = nlohmann::json::array();
  for (const auto& p : report.sweep) {
    const double db = std::isfinite(p.result.psnr_db) ? p.result.psnr_db : 999.0;
    csv << p.format << "," << p.bits << "," << db << "," << p.result.max_abs << ","
        << (p.result.meets ? 1 : 0) << "\n";
    sweep.push_back({{"format", p.format},
                     {"bits", p.bits},
                     {"psnr_db", db},
                     {"max_abs", p.result.max_abs},
                     {"meets", p.result.meets}});
  }
  nlohmann::json alone;
  for (const auto& [name, bits] : report.narrowest_alone) alone[name] = bits;
  const nlohmann::json json = {
      {"source", scene.source},
      {"budget", {{"psnr_db", budget.min_psnr_db}, {"max_abs", budget.max_abs}}},
      {"defaults", evaluation_json(report.defaults)},
      {"narrowest_alone", alone},
      {"joint", evaluation_json(report.joint)},
      {"sweep", sweep},
      {"evaluations", report.evaluations}};
  write_json(args.out + ".json", json);
  try {
    write_text(args.out + ".csv", csv.str());
    const std::string folder = std::filesystem::path(args.out).parent_path().string();
    run_plot_script("precision_plot.py", {args.out}, folder.empty() ? "." : folder);
  } catch (...) {
    std::remove((args.out + ".json").c_str());
    std::remove((args.out + ".csv").c_str());
    throw;
  }

  std::printf("erp precision on %s: budget PSNR >= %.1f dB, max error <= %d/255 (%d frames)\n",
              scene.source.c_str(), budget.min_psnr_db, budget.max_abs, report.evaluations);
  std::printf("%-20s %8s %14s %8s\n", "format", "default", "narrowest alone", "joint");
  for (const auto& [name, bits] : report.narrowest_alone) {
    int def = 0, joint = 0;
    for (const hw::FormatField& f : hw::kFormatFields) {
      if (name == f.name)
        def = hw::kDefaultFormats.*(f.member), joint = report.joint.formats.*(f.member);
    }
    std::printf("%-20s %8d %14s %8d\n", name.c_str(), def,
                bits < 0 ? "none" : std::to_string(bits).c_str(), joint);
  }
  std::printf("defaults: PSNR %.2f dB, max %d/255; joint: PSNR %.2f dB, max %d/255 (%s)\n",
              report.defaults.psnr_db, report.defaults.max_abs, report.joint.psnr_db,
              report.joint.max_abs, report.joint.meets ? "meets the budget" : "misses the budget");
  std::printf("wrote %s.json, %s.csv, %s\n", args.out.c_str(), args.out.c_str(), png.c_str());
}

}  // namespace

void add_precision_command(CLI::App& app) {
  auto args = std::make_shared<PrecisionArgs>();
  CLI::App* cmd = app.add_subcommand(
      "precision",
      "Find the narrowest fixed-point widths within an error budget of the float model");
  args->scene.add_to(*cmd);
  cmd->add_option("--psnr", args->psnr, "Minimum PSNR in dB (8-bit RGB)")->capture_default_str();
  cmd->add_option("--max-err", args->max_err, "Largest 8-bit difference allowed")
      ->capture_default_str();
  cmd->add_option("--formats", args->formats, "Comma list of formats to sweep (default: all)");
  args->model.add_to(*cmd);
  cmd->add_option("--out", args->out, "Output prefix for .json, .csv and .png")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)")
      ->capture_default_str();
  cmd->callback([args] { run_precision(*args); });
}

}  // namespace erp::app
