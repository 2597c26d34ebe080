#include "app/report_command.h"

#include <sys/stat.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "app/cli_main.h"
#include "app/plot_script.h"
#include "app/report_filter.h"
#include "app/report_page.h"
#include "reference/error.h"
#include "reference/frame.h"
#include "reference/ground_truth.h"
#include "reference/stats.h"

namespace erp::app {
namespace {

struct ReportArgs {
  std::string out;
  int size = 128, threads = 0;
};

// Progress on stderr: the step, what it is, and the seconds so far.
class Progress {
 public:
  explicit Progress(int steps) : steps_(steps), start_(std::chrono::steady_clock::now()) {}
  void step(const std::string& what) {
    std::fprintf(stderr, "erp report: [%d/%d] %s (%.1f s)\n", ++done_, steps_, what.c_str(),
                 seconds_since(start_));
  }
  double seconds() const { return seconds_since(start_); }

 private:
  int steps_, done_ = 0;
  std::chrono::steady_clock::time_point start_;
};

// The paper's two views of an N^3 volume at its Figure 6 and 7 setting: the image plane on the
// front face at 2 pixels per voxel. View 0: eye N/4 in front, 127 degrees; view 1: eye N/2 in
// front, 90 degrees (its Figure 7: eye (128, 128, -128) for 256^3).
Scene paper_scene(const std::string& phantom, int view, int image_size) {
  SceneRequest req;
  req.phantom = phantom;
  Scene scene = load_scene(req);
  const double n = scene.volume.dims[0];
  scene.view.eye = Vec3{0.5 * n, 0.5 * n, view == 0 ? -0.25 * n : -0.5 * n};
  scene.view.look_at = Vec3{0.5 * n, 0.5 * n, 0.5 * n};
  scene.view.fov_deg = view == 0 ? 127 : 90;
  scene.view.width = scene.view.height = image_size;
  return scene;
}

nlohmann::json difference_json(const ImageDifference& d) {
  return {{"psnr_db", d.psnr_db},
          {"max_abs", d.max_abs},
          {"max_grey", d.max_grey},
          {"mean_grey", d.mean_grey},
          {"max_grey_at", {d.max_grey_x, d.max_grey_y}}};
}

Frame render_method(const Scene& scene, Method method, ThreadPool& pool,
                    WarpFilter filter = WarpFilter::kFootprintTent) {
  RenderOptions options;
  options.method = method;
  options.warp_filter = filter;
  return render_frame(scene, options, pool);
}

// Figures 6 to 8 for one scene: the three methods and the truth, their distances, and the
// difference images scaled so that the largest difference shows white.
nlohmann::json study_scene(const std::string& id, const std::string& title,
                           const std::string& phantom, int view, int n, const std::string& dir,
                           ThreadPool& pool) {
  const Scene scene = paper_scene(phantom, view, 2 * n);
  const GroundTruth truth = render_ground_truth(scene, GroundTruthOptions{}, pool);
  const Frame under = render_method(scene, Method::kUnder, pool);
  const Frame er = render_method(scene, Method::kEr, pool);
  const Frame over = render_method(scene, Method::kOver, pool);
  nlohmann::json j = {{"id", id},
                      {"title", title},
                      {"phantom", phantom},
                      {"eye", {scene.view.eye.x, scene.view.eye.y, scene.view.eye.z}},
                      {"fov_deg", scene.view.fov_deg},
                      {"image_size", 2 * n},
                      {"rays_per_pixel", truth.rays_per_pixel}};
  const std::pair<const char*, const Image*> images[] = {{"under", &under.image},
                                                         {"er", &er.image},
                                                         {"over", &over.image},
                                                         {"reference", &truth.image}};
  for (const auto& [name, image] : images) {
    const std::string file = "fig67_" + id + "_" + name + ".png";
    write_image(dir + "/" + file, *image);
    j["images"][name] = file;
  }
  j["samples"] = {{"under", under.result.samples},
                  {"er", er.result.samples},
                  {"over", over.result.samples},
                  {"reference", truth.samples}};
  for (const auto& [name, image] : images) {
    if (image != &truth.image)
      j["vs_reference"][name] = difference_json(compare_rgb8(*image, truth.image));
  }
  j["er_vs_over"] = difference_json(compare_rgb8(er.image, over.image));
  // The filter between baseplane and image: each method through each, against the truth.
  for (WarpFilter filter :
       {WarpFilter::kFootprintTent, WarpFilter::kBilinear, WarpFilter::kGaussian}) {
    for (Method m : {Method::kUnder, Method::kEr, Method::kOver}) {
      const ImageDifference d =
          compare_rgb8(render_method(scene, m, pool, filter).image, truth.image);
      j["warp_filters"][warp_filter_name(filter)][method_name(m)] = difference_json(d);
    }
  }
  const std::tuple<const char*, const Image*, const Image*> pairs[] = {
      {"er_vs_over", &er.image, &over.image},
      {"er_vs_reference", &er.image, &truth.image},
      {"under_vs_reference", &under.image, &truth.image},
      {"over_vs_reference", &over.image, &truth.image}};
  for (const auto& [name, a, b] : pairs) {
    const ImageDifference d = compare_rgb8(*a, *b);
    const double gain = 255.0 / std::max(1.0, d.max_grey);
    const std::string file = "fig8_" + id + "_" + name + ".png";
    write_image(dir + "/" + file, grey_difference_image(*a, *b, gain));
    j["differences"][name] = {{"file", file},
                              {"gain", gain},
                              {"max_grey", d.max_grey},
                              {"mean_grey", d.mean_grey},
                              {"max_grey_at", {d.max_grey_x, d.max_grey_y}}};
  }
  return j;
}

// The paper's "at most 5/256" (its Figure 8, on the Figure 7 scene): ER against oversampling
// at image sizes from 2 pixels per voxel down, largest and mean grey-level difference.
nlohmann::json study_claim(int n, ThreadPool& pool) {
  nlohmann::json rows = nlohmann::json::array();
  for (int size = 2 * n; size >= 8 && size >= n / 8; size /= 2) {
    const Scene scene = paper_scene("checker:" + std::to_string(n) + ":3", 1, size);
    const ImageDifference d = compare_rgb8(render_method(scene, Method::kEr, pool).image,
                                           render_method(scene, Method::kOver, pool).image);
    rows.push_back({{"image_size", size},
                    {"pixels_per_voxel", static_cast<double>(size) / n},
                    {"max_grey", d.max_grey},
                    {"mean_grey", d.mean_grey},
                    {"psnr_db", d.psnr_db},
                    {"max_grey_at", {d.max_grey_x, d.max_grey_y}}});
  }
  return {{"scene", "checker:" + std::to_string(n) + ":3, eye (N/2, N/2, -N/2), 90 degrees"},
          {"rows", rows}};
}

// Where in depth ER and oversampling differ, on the Figure 7 scene at 2 pixels per voxel: each
// pixel is put in the ER region holding the slice where the reference's rays turn half opaque,
// and the grey-level differences are summed per region (more merges lie behind deeper ones).
nlohmann::json study_depth(int n, ThreadPool& pool) {
  const Scene scene = paper_scene("checker:" + std::to_string(n) + ":3", 1, 2 * n);
  const GroundTruth truth = render_ground_truth(scene, GroundTruthOptions{}, pool);
  const Frame er = render_method(scene, Method::kEr, pool);
  const Frame over = render_method(scene, Method::kOver, pool);
  const std::vector<double> grey = grey_differences(er.image, over.image);
  const std::vector<Region>& regions = er.result.plan.regions;
  std::vector<double> sum(regions.size(), 0), largest(regions.size(), 0);
  std::vector<long long> pixels(regions.size(), 0);
  const int depth_slices = scene.volume.dims[truth.major_axis];
  for (std::size_t p = 0; p < truth.depth_slice.size(); ++p) {
    if (truth.depth_slice[p] < 0) continue;
    const int k = static_cast<int>(std::lround(truth.depth_slice[p]));
    const int z = truth.increasing ? k : depth_slices - 1 - k;  // render-frame slice
    for (std::size_t i = 0; i < regions.size(); ++i) {
      if (z < regions[i].slice_first || z > regions[i].slice_last) continue;
      const double d = grey[p];
      sum[i] += d, largest[i] = std::max(largest[i], d), ++pixels[i];
    }
  }
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t i = 0; i < regions.size(); ++i) {
    rows.push_back({{"region", static_cast<int>(i)},
                    {"slices", {regions[i].slice_first, regions[i].slice_last}},
                    {"pixels", pixels[i]},
                    {"mean_grey", pixels[i] > 0 ? sum[i] / pixels[i] : 0.0},
                    {"max_grey", largest[i]}});
  }
  return {{"scene", "checker:" + std::to_string(n) + ":3, eye (N/2, N/2, -N/2), 90 degrees, " +
                        std::to_string(2 * n) + "x" + std::to_string(2 * n)},
          {"rows", rows}};
}

// Figure 9: the work of each method against eye distance, measured from the plans (in-volume
// samples per slice, summed), beside the paper's equations 10, 11, 13 and 14.
nlohmann::json study_work(int n) {
  nlohmann::json rows = nlohmann::json::array();
  nlohmann::json per_slice;
  const Method methods[] = {Method::kUnder, Method::kEr, Method::kOver};
  for (double fraction : {1.0 / 32, 1.0 / 16, 1.0 / 8, 1.0 / 4, 1.0 / 2, 1.0, 2.0, 4.0}) {
    const double e = fraction * n;
    ViewSpec view;
    view.eye = Vec3{0.5 * n, 0.5 * n, -e};
    view.look_at = Vec3{0.5 * n, 0.5 * n, 0.5 * n};
    view.fov_deg = 90;
    const Camera camera = make_camera(view);
    nlohmann::json row = {{"e", e}};
    for (Method m : methods) {
      try {
        const RenderPlan plan = make_plan({n, n, n}, {1, 1, 1}, camera, m);
        long long total = 0;
        std::vector<long long> slices;
        for (int z = 0; z < n; ++z) {
          slices.push_back(plan.slice_rays(z).samples());
          total += slices.back();
        }
        row[method_name(m)] = total;
        if (fraction == 1.0 / 4) per_slice[method_name(m)] = slices;
      } catch (const InputError&) {
        row[method_name(m)] = nullptr;  // oversampling's window past the limit
      }
    }
    double eq10 = 0, eq11 = 0;
    for (int z = 0; z < n; ++z) {
      const double over_axis = (n - 1) * (e + n - 1) / (e + z) + 1;
      const double under_axis = (n - 1) * e / (e + z) + 1;
      eq10 += over_axis * over_axis, eq11 += under_axis * under_axis;
    }
    row["eq10"] = eq10;
    row["eq11"] = eq11;
    row["eq13"] = 4.0 * n * n * n;
    row["eq14"] = 1.0 * n * n * n;
    rows.push_back(row);
  }
  per_slice["e"] = 0.25 * n;
  return {{"rows", rows}, {"per_slice", per_slice}};
}

// The fixed-vs-float section: the width search of `erp precision` (in erp-sim beside this
// executable) on a phantom of half the size, its plot and table read back from its JSON.
nlohmann::json run_precision(const std::string& dir, int n) {
  const std::string helper = sibling_executable("erp-sim");
  const int m = std::max(32, n / 2);
  const std::string command = "'" + helper + "' precision --phantom checker:" + std::to_string(m) +
                              " --size " + std::to_string(2 * m) + "x" + std::to_string(2 * m) +
                              " --out '" + dir + "/precision' >'" + dir + "/precision.log' 2>&1";
  if (std::system(command.c_str()) != 0) {
    throw InputError("erp precision failed (see " + dir + "/precision.log)");
  }
  std::filesystem::remove(dir + "/precision.log");
  std::ifstream in(dir + "/precision.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j.erase("sweep");  // the plot shows it
  j["plot"] = "precision.png";
  return j;
}

void run_report(const ReportArgs& args) {
  if (args.out.empty()) throw InputError("--out DIR is required");
  if (args.size < 16 || args.size > 512) throw InputError("--volume-size must be in [16, 512]");
  if (args.threads < 0) throw InputError("--threads must be 0 (all cores) or more");
  // Written beside the target and moved into place when complete.
  const std::string dir = args.out + ".partial";
  std::filesystem::remove_all(dir);
  if (!std::filesystem::create_directories(dir)) {
    throw InputError("cannot create the report folder '" + dir + "'");
  }
  try {
    ThreadPool pool(args.threads);
    const int n = args.size;
    Progress progress(11);
    nlohmann::json report = {{"volume_size", n}, {"threads", pool.size()}};
    const std::string size = std::to_string(n);
    const struct {
      const char *id, *title, *phantom_suffix;
      int view;
    } scenes[] = {{"checker5_view127", "5^3 cubes, eye N/4 in front, 127 degrees", "", 0},
                  {"checker5_view90", "5^3 cubes, eye N/2 in front, 90 degrees", "", 1},
                  {"checker3_view127", "3^3 cubes, eye N/4 in front, 127 degrees", ":3", 0},
                  {"checker3_view90", "3^3 cubes, eye N/2 in front, 90 degrees", ":3", 1}};
    for (const auto& s : scenes) {
      progress.step(std::string("figures 6 to 8: ") + s.id);
      report["scenes"].push_back(
          study_scene(s.id, s.title, "checker:" + size + s.phantom_suffix, s.view, n, dir, pool));
    }
    progress.step("the 5/256 claim: ER against oversampling by image size");
    report["claim"] = study_claim(n, pool);
    progress.step("where in depth ER and oversampling differ");
    report["depth"] = study_depth(n, pool);
    progress.step("figure 9: work against eye distance");
    report["work"] = study_work(n);
    progress.step("the effective filter of two cascaded merges, float and fixed point");
    report["cascaded_merges"] = measure_cascaded_merges();
    progress.step("fixed against float: erp precision");
    report["precision"] = run_precision(dir, n);
    report["plots"] = {
        {"work", "fig9_work.png"}, {"per_slice", "fig9_per_slice.png"}, {"claim", "claim.png"}};
    write_json(dir + "/report.json", report);
    progress.step("plots (scripts/report_plots.py)");
    run_plot_script("report_plots.py", {dir}, dir);
    progress.step("the page");
    report["seconds"] = progress.seconds();
    write_json(dir + "/report.json", report);
    write_text(dir + "/index.html", report_page(report));
    std::filesystem::remove_all(args.out);
    std::filesystem::rename(dir, args.out);
    std::fprintf(stderr, "erp report: %s/index.html in %.1f s\n", args.out.c_str(),
                 progress.seconds());
  } catch (...) {
    std::filesystem::remove_all(dir);
    throw;
  }
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "report", "The paper's figures 6 to 9 reproduced against a ground truth, as an HTML page");
  cmd->add_option("--out", args->out, "Folder for index.html, its images and report.json")
      ->required();
  cmd->add_option("--volume-size", args->size, "Phantom size N (N^3 voxels, images 2N x 2N)")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)")
      ->capture_default_str();
  cmd->callback([args] { run_report(*args); });
}

}  // namespace erp::app
