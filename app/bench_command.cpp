#include "app/bench_command.h"

#include <cstdio>
#include <memory>
#include <sstream>

#include "host/golden_frame.h"
#include "reference/error.h"
#include "reference/frame.h"
#include "reference/stats.h"

namespace erp::app {
namespace {

struct BenchArgs {
  int size = 256, repeat = 3, threads = 0;
  std::string methods = "er,er-f2b,under,over,fixed-er,fixed-er-f2b", image = "512x512", json;
};

struct Variant {
  std::string name;
  RenderOptions options;
  bool fixed = false;
};

Variant parse_variant(const std::string& name) {
  Variant v{name, {}};
  // "fixed-<method>" is the golden model of the same method.
  if (name.rfind("fixed-", 0) == 0) {
    v = parse_variant(name.substr(6));
    v.name = name;
    v.fixed = true;
    return v;
  }
  if (name == "er") return v;
  if (name == "er-f2b") {
    v.options.order = Order::kFrontToBack;
    return v;
  }
  if (name == "under" || name == "over") {
    v.options.method = parse_method(name);
    return v;
  }
  throw InputError("unknown bench method '" + name +
                   "' (expected er, er-f2b, under, over, each optionally prefixed fixed-)");
}

void run_bench(const BenchArgs& args) {
  if (args.repeat < 1 || args.repeat > 100) throw InputError("--repeat must be in [1, 100]");
  std::vector<Variant> variants;
  std::stringstream list(args.methods);
  for (std::string item; std::getline(list, item, ',');) variants.push_back(parse_variant(item));
  SceneRequest request;
  request.phantom = "checker:" + std::to_string(args.size);
  const auto x = args.image.find('x');
  try {
    request.width = std::stoi(args.image.substr(0, x));
    request.height = std::stoi(args.image.substr(x + 1));
  } catch (const std::exception&) {
    throw InputError("--size '" + args.image + "' must be WxH");
  }
  const Scene scene = load_scene(request);
  ThreadPool pool(args.threads);
  std::printf(
      "erp bench: checker:%d, paper view (eye %.0f,%.0f,%.0f, %.0f deg), %dx%d, %d threads, "
      "best of %d\n",
      args.size, scene.view.eye.x, scene.view.eye.y, scene.view.eye.z, scene.view.fov_deg,
      scene.view.width, scene.view.height, pool.size(), args.repeat);
  std::printf("%-10s %-13s %14s %12s %12s %14s\n", "model", "method", "samples", "render ms",
              "frame ms", "Msamples/s");
  nlohmann::json rows = nlohmann::json::array();
  for (const Variant& v : variants) {
    double best_render = 1e300, best_frame = 1e300;
    long long samples = 0;
    for (int r = 0; r < args.repeat; ++r) {
      const Frame f =
          v.fixed ? host::render_golden_frame(scene, v.options, hw::kDefaultFormats, pool).frame
                  : render_frame(scene, v.options, pool);
      best_render = std::min(best_render, f.times.render_s);
      best_frame = std::min(best_frame, f.times.prepare_s + f.times.render_s + f.times.warp_s);
      samples = f.result.samples;
    }
    const double rate = samples / best_render / 1e6;
    const char* model = v.fixed ? "fixed" : "float";
    std::printf("%-10s %-13s %14lld %12.1f %12.1f %14.1f\n", model, v.name.c_str(), samples,
                best_render * 1e3, best_frame * 1e3, rate);
    std::fflush(stdout);
    rows.push_back({{"model", model},
                    {"method", v.name},
                    {"samples", samples},
                    {"render_ms", best_render * 1e3},
                    {"frame_ms", best_frame * 1e3},
                    {"msamples_per_s", rate}});
  }
  if (!args.json.empty()) write_json(args.json, {{"threads", pool.size()}, {"results", rows}});
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "Time each method on the paper's checker scene");
  cmd->add_option("--volume-size", args->size, "Phantom size N (N^3 voxels)")
      ->capture_default_str();
  cmd->add_option("--methods", args->methods,
                  "Comma list of er, er-f2b, under, over; fixed-<method> for the golden model")
      ->capture_default_str();
  cmd->add_option("--size", args->image, "Image size WxH")->capture_default_str();
  cmd->add_option("--repeat", args->repeat, "Runs per method (best is reported)")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)")
      ->capture_default_str();
  cmd->add_option("--json", args->json, "Also write the figures as JSON");
  cmd->callback([args] { run_bench(*args); });
}

}  // namespace erp::app
