#include "app/bench_command.h"

#include <cstdio>
#include <map>
#include <memory>
#include <sstream>

#include "host/golden_frame.h"
#include "reference/error.h"
#include "reference/frame.h"
#include "reference/stats.h"

namespace erp::app {
namespace {

struct BenchArgs {
  int repeat = 3;
  std::string sizes = "256", threads = "0", views = "paper";
  std::string methods = "er,er-f2b,under,over,fixed-er,fixed-er-f2b", image = "auto", json;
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

std::vector<int> parse_int_list(const std::string& option, const std::string& text, int lo,
                                int hi) {
  std::vector<int> values;
  std::stringstream list(text);
  for (std::string item; std::getline(list, item, ',');) {
    std::size_t used = 0;
    int v = 0;
    try {
      v = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || v < lo || v > hi) {
      throw InputError(option + " '" + item + "' must be an integer in [" + std::to_string(lo) +
                       ", " + std::to_string(hi) + "]");
    }
    values.push_back(v);
  }
  if (values.empty()) throw InputError(option + " is empty");
  return values;
}

// The paper view (eye N/4 in front of the -z face, 127 degrees) or the same view turned to
// look from beyond the +x or +y face, where the render frame is a transpose of the stored one.
ViewSpec bench_view(const ViewSpec& paper, const std::string& view, int n) {
  const double c = 0.5 * n, out = 0.75 * n;
  ViewSpec v = paper;
  if (view == "paper") return v;
  v.look_at = Vec3{c, c, c};
  if (view == "+x") {
    v.eye = Vec3{c + out, c, c};
  } else if (view == "+y") {
    v.eye = Vec3{c, c + out, c};
    v.up = Vec3{0, 0, 1};
  } else {
    throw InputError("unknown bench view '" + view + "' (expected paper, +x or +y)");
  }
  return v;
}

struct Timing {
  double render_s = 1e300, frame_s = 1e300;
  long long samples = 0;
};

Timing time_variant(const Scene& scene, const Variant& v, ThreadPool& pool, int repeat) {
  Timing t;
  // One untimed frame first: the first frame of a process also pays for the allocator's growth.
  for (int r = -1; r < repeat; ++r) {
    const Frame f =
        v.fixed ? host::render_golden_frame(scene, v.options, hw::kDefaultFormats, pool).frame
                : render_frame(scene, v.options, pool);
    if (r < 0) continue;
    t.render_s = std::min(t.render_s, f.times.render_s);
    t.frame_s = std::min(t.frame_s, f.times.prepare_s + f.times.render_s + f.times.warp_s);
    t.samples = f.result.samples;
  }
  return t;
}

void run_bench(const BenchArgs& args) {
  if (args.repeat < 1 || args.repeat > 100) throw InputError("--repeat must be in [1, 100]");
  std::vector<Variant> variants;
  std::stringstream list(args.methods);
  for (std::string item; std::getline(list, item, ',');) variants.push_back(parse_variant(item));
  if (variants.empty()) throw InputError("--methods is empty");
  const std::vector<int> sizes = parse_int_list("--volume-size", args.sizes, 16, 1024);
  const std::vector<int> thread_counts = parse_int_list("--threads", args.threads, 0, 256);
  std::vector<std::string> views;
  std::stringstream view_list(args.views);
  for (std::string item; std::getline(view_list, item, ',');) {
    bench_view(ViewSpec{}, item, 16);  // refuses an unknown view before any work
    views.push_back(item);
  }
  if (views.empty()) throw InputError("--views is empty");
  // "auto": 2N x 2N, the paper scene's 512x512 for 256^3, so the work per sample does not
  // change with N.
  int width = 0, height = 0;
  if (args.image != "auto") {
    const auto x = args.image.find('x');
    try {
      std::size_t used_w = 0, used_h = 0;
      width = std::stoi(args.image.substr(0, x), &used_w);
      height = std::stoi(args.image.substr(x + 1), &used_h);
      if (x == std::string::npos || used_w != x || used_h != args.image.size() - x - 1) throw 0;
    } catch (...) {
      throw InputError("--size '" + args.image + "' must be WxH or auto");
    }
  }
  std::vector<std::unique_ptr<ThreadPool>> pools;
  for (int t : thread_counts) pools.push_back(std::make_unique<ThreadPool>(t));
  std::printf("erp bench: checker phantom, image %s, best of %d after one warm-up frame\n",
              args.image == "auto" ? "2N x 2N" : args.image.c_str(), args.repeat);
  std::printf("%5s %-6s %7s %-6s %-13s %12s %10s %10s %10s %11s\n", "N", "view", "threads", "model",
              "method", "samples", "render ms", "frame ms", "ns/sample", "Msamples/s");
  nlohmann::json rows = nlohmann::json::array();
  std::vector<std::string> speedups, ratios;
  for (int n : sizes) {
    SceneRequest scene_request;
    scene_request.phantom = "checker:" + std::to_string(n);
    scene_request.width = width > 0 ? width : 2 * n;
    scene_request.height = height > 0 ? height : 2 * n;
    Scene scene = load_scene(scene_request);
    const ViewSpec paper = scene.view;
    for (const std::string& view : views) {
      scene.view = bench_view(paper, view, n);
      std::map<std::string, std::vector<Timing>> by_variant;  // frame times per thread count
      for (const Variant& v : variants) {
        std::vector<Timing>& by_threads = by_variant[v.name];
        for (auto& pool : pools) {
          const Timing t = time_variant(scene, v, *pool, args.repeat);
          by_threads.push_back(t);
          const char* model = v.fixed ? "fixed" : "float";
          const double ns_per_sample = t.frame_s * 1e9 / std::max(1LL, t.samples);
          const double rate = t.samples / t.render_s / 1e6;
          std::printf("%5d %-6s %7d %-6s %-13s %12lld %10.1f %10.1f %10.2f %11.1f\n", n,
                      view.c_str(), pool->size(), model, v.name.c_str(), t.samples,
                      t.render_s * 1e3, t.frame_s * 1e3, ns_per_sample, rate);
          std::fflush(stdout);
          rows.push_back({{"volume_size", n},
                          {"view", view},
                          {"threads", pool->size()},
                          {"model", model},
                          {"method", v.name},
                          {"samples", t.samples},
                          {"render_ms", t.render_s * 1e3},
                          {"frame_ms", t.frame_s * 1e3},
                          {"ns_per_sample", ns_per_sample},
                          {"msamples_per_s", rate}});
        }
        for (std::size_t k = 1; k < pools.size(); ++k) {
          char line[160];
          std::snprintf(line, sizeof line,
                        "%5d %-6s %-13s %d vs %d threads: render %.2fx, frame %.2fx", n,
                        view.c_str(), v.name.c_str(), pools[k]->size(), pools[0]->size(),
                        by_threads[0].render_s / by_threads[k].render_s,
                        by_threads[0].frame_s / by_threads[k].frame_s);
          speedups.push_back(line);
        }
      }
      // The golden model against the float one, where both ran.
      for (const Variant& v : variants) {
        if (!v.fixed) continue;
        const auto fl = by_variant.find(v.name.substr(std::string("fixed-").size()));
        if (fl == by_variant.end()) continue;
        for (std::size_t k = 0; k < pools.size(); ++k) {
          char line[160];
          std::snprintf(line, sizeof line, "%5d %-6s %-13s %d thread(s): frame %.2fx the float %s",
                        n, view.c_str(), v.name.c_str(), pools[k]->size(),
                        by_variant[v.name][k].frame_s / fl->second[k].frame_s, fl->first.c_str());
          ratios.push_back(line);
        }
      }
    }
  }
  if (!speedups.empty()) {
    std::printf("speed-up (frame time of the first thread count over each other):\n");
    for (const std::string& line : speedups) std::printf("%s\n", line.c_str());
  }
  if (!ratios.empty()) {
    std::printf("golden against float (fixed frame time over the float one's):\n");
    for (const std::string& line : ratios) std::printf("%s\n", line.c_str());
  }
  if (!args.json.empty()) write_json(args.json, {{"results", rows}});
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "Time each method on the paper's checker scene");
  cmd->add_option("--volume-size", args->sizes,
                  "Phantom size N (N^3 voxels), or a comma list of sizes")
      ->capture_default_str();
  cmd->add_option("--views", args->views,
                  "Comma list of paper (eye beyond -z), +x, +y (the paper view turned to look "
                  "from beyond that face)")
      ->capture_default_str();
  cmd->add_option("--methods", args->methods,
                  "Comma list of er, er-f2b, under, over; fixed-<method> for the golden model")
      ->capture_default_str();
  cmd->add_option("--size", args->image, "Image size WxH, or auto: 2N x 2N")->capture_default_str();
  cmd->add_option("--repeat", args->repeat, "Runs per method (best is reported)")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads,
                  "Worker threads (0: all cores), or a comma list to compare, e.g. 1,2")
      ->capture_default_str();
  cmd->add_option("--json", args->json, "Also write the figures as JSON");
  cmd->callback([args] { run_bench(*args); });
}

}  // namespace erp::app
