#include "app/render_command.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/scene_options.h"
#include "host/formats_text.h"
#include "host/golden_frame.h"
#include "reference/error.h"
#include "reference/frame.h"
#include "reference/stats.h"
#include "reference/warp.h"

namespace erp::app {
namespace {

struct RenderArgs {
  SceneOptions scene;
  std::string precision = "float", method = "er", order = "b2f", shading = "phong";
  std::string out = "erp.png", baseplane, stats, bits;
  int threads = 0;
};

void run_render(const RenderArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  // Everything that can be checked before the work is checked first.
  const bool fixed = args.precision == "fixed";
  if (!fixed && args.precision != "float") {
    throw InputError("--precision '" + args.precision + "' must be float or fixed");
  }
  RenderOptions options;
  options.method = parse_method(args.method);
  options.order = parse_order(args.order);
  options.shading = parse_shading(args.shading);
  if (args.threads < 0) throw InputError("--threads must be 0 (all cores) or more");
  if (!fixed && !args.bits.empty()) throw InputError("--bits applies to --precision fixed");
  const hw::Formats formats = host::parse_format_overrides(args.bits, hw::kDefaultFormats);
  check_image_writable(args.out);
  if (!args.baseplane.empty()) check_image_writable(args.baseplane);
  const SceneRequest request = args.scene.request();
  const Scene scene = load_scene(request);
  TransferFunction::from_spec(scene.tf);  // fail on a bad --tf before loading threads
  ThreadPool pool(args.threads);
  host::GoldenFrame golden;
  if (fixed) golden = host::render_golden_frame(scene, options, formats, pool);
  const Frame frame = fixed ? std::move(golden.frame) : render_frame(scene, options, pool);

  // Outputs last, each complete or absent; a later failure removes the earlier files.
  std::vector<std::string> written;
  try {
    write_image(args.out, frame.image);
    written.push_back(args.out);
    if (!args.baseplane.empty()) {
      write_image(args.baseplane, baseplane_image(frame.result.baseplane));
      written.push_back(args.baseplane);
    }
    if (!args.stats.empty()) {
      const double total =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const Volume& v = scene.volume;
      nlohmann::json stats = {
          {"source", scene.source},
          {"precision", args.precision},
          {"method", args.method},
          {"order", args.order},
          {"shading", args.shading},
          {"tf", scene.tf},
          {"threads", pool.size()},
          {"volume",
           {{"dims", {v.dims[0], v.dims[1], v.dims[2]}},
            {"spacing", {v.spacing[0], v.spacing[1], v.spacing[2]}},
            {"window", {scene.window.lo, scene.window.hi}}}},
          {"view",
           {{"eye", {scene.view.eye.x, scene.view.eye.y, scene.view.eye.z}},
            {"look_at", {scene.view.look_at.x, scene.view.look_at.y, scene.view.look_at.z}},
            {"up", {scene.view.up.x, scene.view.up.y, scene.view.up.z}},
            {"fov_deg", scene.view.fov_deg},
            {"size", {scene.view.width, scene.view.height}}}},
          {"plan", plan_json(frame.result.plan)},
          {"samples", samples_json(frame.result)},
          {"time_s",
           {{"prepare", frame.times.prepare_s},
            {"render", frame.times.render_s},
            {"warp", frame.times.warp_s},
            {"total", total}}},
          {"samples_per_second", frame.result.samples / std::max(frame.times.render_s, 1e-9)}};
      if (fixed) {
        stats["formats"] = host::formats_json(formats);
        char hash[40];
        std::snprintf(hash, sizeof hash, "%016llx",
                      static_cast<unsigned long long>(golden.baseplane_hash));
        stats["content_hash"] = {{"baseplane_fnv1a64", hash}};
        std::snprintf(hash, sizeof hash, "%016llx",
                      static_cast<unsigned long long>(golden.image_hash));
        stats["content_hash"]["image_rgb8_fnv1a64"] = hash;
      }
      write_json(args.stats, stats);
      written.push_back(args.stats);
    }
  } catch (...) {
    for (const auto& f : written) std::remove(f.c_str());
    throw;
  }
  std::cerr << "erp render: " << args.precision << " " << method_name(options.method) << " "
            << order_name(options.order) << ", " << frame.result.plan.regions.size()
            << " region(s), " << frame.result.samples << " samples in " << frame.times.render_s
            << " s -> " << args.out << "\n";
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Render a frame with the reference model");
  args->scene.add_to(*cmd);
  cmd->add_option("--precision", args->precision, "float (reference) or fixed (golden)")
      ->capture_default_str();
  cmd->add_option("--bits", args->bits,
                  "Fixed-point widths NAME=BITS[,...] over constraints/formats.json");
  cmd->add_option("--method", args->method, "er, under or over")->capture_default_str();
  cmd->add_option("--order", args->order, "b2f (merge) or f2b (split, early termination)")
      ->capture_default_str();
  cmd->add_option("--shading", args->shading, "phong or none")->capture_default_str();
  cmd->add_option("--out", args->out, "Output image (format by extension)")->capture_default_str();
  cmd->add_option("--baseplane", args->baseplane, "Also write the pre-warp baseplane image");
  cmd->add_option("--stats", args->stats, "Write plan, per-slice samples and times as JSON");
  cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)")
      ->capture_default_str();
  cmd->callback([args] { run_render(*args); });
}

}  // namespace erp::app
