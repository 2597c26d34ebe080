#include "app/render_command.h"

#include <chrono>
#include <iostream>
#include <memory>

#include "app/model_options.h"
#include "app/scene_options.h"
#include "host/formats_text.h"
#include "host/golden_frame.h"
#include "reference/error.h"
#include "reference/stats.h"

namespace erp::app {
namespace {

struct RenderArgs {
  SceneOptions scene;
  ModelOptions model;
  std::string precision = "float";
  std::string out = "erp.png", baseplane, stats;
  int threads = 0;
};

nlohmann::json render_stats(const RenderArgs& args, const Scene& scene, const Frame& frame,
                            int threads, double total_s) {
  const Volume& v = scene.volume;
  const ViewSpec& view = scene.view;
  return {{"source", scene.source},
          {"precision", args.precision},
          {"method", args.model.method},
          {"order", args.model.order},
          {"shading", args.model.shading},
          {"tf", scene.tf},
          {"threads", threads},
          {"volume",
           {{"dims", {v.dims[0], v.dims[1], v.dims[2]}},
            {"spacing", {v.spacing[0], v.spacing[1], v.spacing[2]}},
            {"window", {scene.window.lo, scene.window.hi}}}},
          {"view",
           {{"eye", {view.eye.x, view.eye.y, view.eye.z}},
            {"look_at", {view.look_at.x, view.look_at.y, view.look_at.z}},
            {"up", {view.up.x, view.up.y, view.up.z}},
            {"fov_deg", view.fov_deg},
            {"size", {view.width, view.height}}}},
          {"plan", plan_json(frame.result.plan)},
          {"samples", samples_json(frame.result)},
          {"time_s",
           {{"prepare", frame.times.prepare_s},
            {"render", frame.times.render_s},
            {"warp", frame.times.warp_s},
            {"total", total_s}}},
          {"samples_per_second", frame.result.samples / std::max(frame.times.render_s, 1e-9)}};
}

void run_render(const RenderArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  // Everything that can be checked before the work is checked first.
  const bool fixed = args.precision == "fixed";
  if (!fixed && args.precision != "float") {
    throw InputError("--precision '" + args.precision + "' must be float or fixed");
  }
  const RenderOptions options = args.model.render_options();
  if (args.threads < 0) throw InputError("--threads must be 0 (all cores) or more");
  if (!fixed && !args.model.bits.empty()) throw InputError("--bits applies to --precision fixed");
  const hw::Formats formats = args.model.formats();
  check_image_writable(args.out);
  if (!args.baseplane.empty()) check_image_writable(args.baseplane);
  const Scene scene = load_scene(args.scene.request());
  TransferFunction::from_spec(scene.tf);  // fail on a bad --tf before starting threads
  ThreadPool pool(args.threads);
  host::GoldenFrame golden;
  if (fixed) golden = host::render_golden_frame(scene, options, formats, pool);
  const Frame frame = fixed ? std::move(golden.frame) : render_frame(scene, options, pool);

  nlohmann::json stats;
  if (!args.stats.empty()) {
    stats = render_stats(args, scene, frame, pool.size(), seconds_since(start));
    if (fixed) {
      stats["formats"] = host::formats_json(formats);
      stats["content_hash"] = host::content_hash_json(golden);
    }
  }
  write_frame_outputs(frame, args.out, args.baseplane, args.stats, stats);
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
  args->model.add_to(*cmd);
  cmd->add_option("--out", args->out, "Output image (format by extension)")->capture_default_str();
  cmd->add_option("--baseplane", args->baseplane, "Also write the pre-warp baseplane image");
  cmd->add_option("--stats", args->stats, "Write plan, per-slice samples and times as JSON");
  cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)")
      ->capture_default_str();
  cmd->callback([args] { run_render(*args); });
}

}  // namespace erp::app
