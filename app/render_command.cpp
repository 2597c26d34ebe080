#include "app/render_command.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/model_options.h"
#include "app/scene_options.h"
#include "host/formats_text.h"
#include "host/golden_frame.h"
#include "reference/error.h"
#include "reference/ground_truth.h"
#include "reference/stats.h"

namespace erp::app {
namespace {

struct RenderArgs {
  SceneOptions scene;
  ModelOptions model;
  std::string precision = "float";
  std::string out = "erp.png", baseplane, stats;
  int threads = 0;
  int rays_per_pixel = 0;  // --method reference: K x K rays per pixel, 0 for the default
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
            {"window", {scene.window.lo, scene.window.hi}},
            {"orientation", v.orientation ? v.orientation->source : "none"}}},
          {"view",
           {{"eye", {view.eye.x, view.eye.y, view.eye.z}},
            {"look_at", {view.look_at.x, view.look_at.y, view.look_at.z}},
            {"up", {view.up.x, view.up.y, view.up.z}},
            {"fov_deg", view.fov_deg},
            {"size", {view.width, view.height}},
            {"mirrored", view.mirrored}}},
          {"plan", plan_json(frame.result.plan)},
          {"samples", samples_json(frame.result)},
          {"time_s",
           {{"prepare", frame.times.prepare_s},
            {"render", frame.times.render_s},
            {"warp", frame.times.warp_s},
            {"total", total_s}}},
          {"samples_per_second", frame.result.samples / std::max(frame.times.render_s, 1e-9)}};
}

// The image-order ground truth (reference/ground_truth.h), with progress on stderr.
void run_reference(const RenderArgs& args, std::chrono::steady_clock::time_point start) {
  if (args.precision != "float") throw InputError("--method reference is float only");
  if (!args.baseplane.empty()) throw InputError("--method reference has no baseplane");
  if (!args.model.bits.empty()) throw InputError("--bits applies to --precision fixed");
  if (args.threads < 0) throw InputError("--threads must be 0 (all cores) or more");
  if (args.rays_per_pixel < 0 || args.rays_per_pixel > 64) {
    throw InputError("--rays-per-pixel must be in [0, 64] (0: the default)");
  }
  GroundTruthOptions options;
  options.shading = parse_shading(args.model.shading);
  options.rays_per_pixel = args.rays_per_pixel;
  check_image_writable(args.out);
  const Scene scene = args.scene.load();
  TransferFunction::from_spec(scene.tf);
  ThreadPool pool(args.threads);
  options.progress = [](double done) {
    std::fprintf(stderr, "erp render: reference %3.0f%%\n", 100 * done);
  };
  const GroundTruth truth = render_ground_truth(scene, options, pool);
  Frame frame;
  frame.image = truth.image;
  nlohmann::json stats;
  if (!args.stats.empty()) {
    const Volume& v = scene.volume;
    const char* axes = "xyz";
    stats = {{"source", scene.source},
             {"precision", "float"},
             {"method", "reference"},
             {"shading", args.model.shading},
             {"tf", scene.tf},
             {"threads", pool.size()},
             {"volume", {{"dims", {v.dims[0], v.dims[1], v.dims[2]}}}},
             {"rays_per_pixel", truth.rays_per_pixel},
             {"major_axis", std::string(truth.increasing ? "+" : "-") + axes[truth.major_axis]},
             {"rays", truth.rays},
             {"samples", {{"total", truth.samples}, {"per_slice", truth.samples_per_slice}}},
             {"time_s", {{"render", truth.seconds}, {"total", seconds_since(start)}}}};
  }
  write_frame_outputs(frame, args.out, "", args.stats, stats);
  std::cerr << "erp render: float reference, " << truth.rays_per_pixel << "x"
            << truth.rays_per_pixel << " rays per pixel, " << truth.samples << " samples in "
            << truth.seconds << " s -> " << args.out << "\n";
}

void run_render(const RenderArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  if (args.model.method == "reference") return run_reference(args, start);
  if (args.rays_per_pixel != 0) throw InputError("--rays-per-pixel applies to --method reference");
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
  const Scene scene = args.scene.load();
  TransferFunction::from_spec(scene.tf);  // fail on a bad --tf before starting threads
  ThreadPool pool(args.threads);
  host::GoldenFrame golden;
  nlohmann::json content_hash;  // hashed before the frame leaves `golden`
  if (fixed) {
    golden = host::render_golden_frame(scene, options, formats, pool);
    if (!args.stats.empty()) content_hash = host::content_hash_json(golden);
  }
  const Frame frame = fixed ? std::move(golden.frame) : render_frame(scene, options, pool);

  nlohmann::json stats;
  if (!args.stats.empty()) {
    stats = render_stats(args, scene, frame, pool.size(), seconds_since(start));
    if (fixed) {
      stats["formats"] = host::formats_json(formats);
      stats["content_hash"] = content_hash;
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
  cmd->add_option("--rays-per-pixel", args->rays_per_pixel,
                  "With --method reference: K for K x K rays per pixel (0: the smallest K "
                  "giving 2 rays per voxel on every slice)")
      ->capture_default_str();
  cmd->callback([args] { run_render(*args); });
}

}  // namespace erp::app
