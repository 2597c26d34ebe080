#include "app/report_filter.h"

#include <cmath>
#include <cstdlib>
#include <vector>

#include "hls/golden/golden.h"
#include "reference/error.h"
#include "reference/ray_buffer.h"
#include "reference/scene.h"

namespace erp::app {
namespace {

hw::WindowAxis window_axis(const Lattice& l) { return {l.lo, l.count()}; }

// Region 2's ray (cx, cy) as a unit impulse, merged down to region 0, read at baseplane ray
// (jx, jy): float, and the fixed-point resampler's words over one (2^accum_bits).
struct Weights {
  double float_weight = 0, fixed_weight = 0;
};
Weights through_two_merges(const RenderPlan& plan, int cx, int cy, int jx, int jy) {
  const Region &r0 = plan.regions[0], &r1 = plan.regions[1], &r2 = plan.regions[2];
  RayBuffer impulse(r2.x, r2.y);
  impulse.at_local(cx - r2.x.lo, cy - r2.y.lo) = {1, 1, 1, 1};
  const RayBuffer once = bartlett_merge(impulse, r2, r1);
  const RayBuffer twice = bartlett_merge(once, r1, r0);
  Weights w;
  w.float_weight = twice.at_local(jx - r0.x.lo, jy - r0.y.lo).a;

  const hw::Formats& f = hw::kDefaultFormats;
  const std::uint32_t one = std::uint32_t{1} << f.accum_bits;
  std::vector<hw::Rgba16> src(static_cast<std::size_t>(r2.x.count()) * r2.y.count());
  src[static_cast<std::size_t>(cy - r2.y.lo) * r2.x.count() + (cx - r2.x.lo)] = {one, one, one,
                                                                                 one};
  std::vector<hw::Rgba16> mid(static_cast<std::size_t>(r1.x.count()) * r1.y.count());
  std::vector<hw::Rgba16> out(static_cast<std::size_t>(r0.x.count()) * r0.y.count());
  hw::bartlett_merge(src.data(), window_axis(r2.x), window_axis(r2.y), r2.continuation_shift_x,
                     r2.continuation_shift_y, mid.data(), window_axis(r1.x), window_axis(r1.y), f);
  hw::bartlett_merge(mid.data(), window_axis(r1.x), window_axis(r1.y), r1.continuation_shift_x,
                     r1.continuation_shift_y, out.data(), window_axis(r0.x), window_axis(r0.y), f);
  w.fixed_weight = out[static_cast<std::size_t>(jy - r0.y.lo) * r0.x.count() + (jx - r0.x.lo)].a /
                   static_cast<double>(one);
  return w;
}

// The baseplane ray whose region-2 centre (ray 2 (2j - s1) - s2 per axis) lies nearest the
// middle of region 2's window, so the whole 9 x 9 footprint is inside it.
int central_ray(const Lattice& l0, const Lattice& l2, int s1, int s2, int& centre) {
  auto ancestor = [&](int j) { return 2 * (2 * j - s1) - s2; };
  const int middle = (l2.lo + l2.hi) / 2;
  int best = l0.lo;
  for (int j = l0.lo; j <= l0.hi; ++j) {
    if (std::abs(ancestor(j) - middle) < std::abs(ancestor(best) - middle)) best = j;
  }
  centre = ancestor(best);
  return best;
}

}  // namespace

nlohmann::json measure_cascaded_merges() {
  SceneRequest req;
  req.phantom = "checker:64";
  const Scene scene = load_scene(req);
  const RenderPlan plan =
      make_plan(scene.volume.dims, scene.volume.spacing, make_camera(scene.view), Method::kEr);
  if (plan.regions.size() < 3) throw InputError("the filter study needs three regions");
  const Region &r1 = plan.regions[1], &r2 = plan.regions[2];
  int cx = 0, cy = 0;
  const int jx =
      central_ray(plan.regions[0].x, r2.x, r1.continuation_shift_x, r2.continuation_shift_x, cx);
  const int jy =
      central_ray(plan.regions[0].y, r2.y, r1.continuation_shift_y, r2.continuation_shift_y, cy);
  nlohmann::json float_rows = nlohmann::json::array(), fixed_rows = nlohmann::json::array();
  std::vector<double> float_x(9, 0), fixed_x(9, 0);
  double largest_difference = 0;
  for (int dy = -4; dy <= 4; ++dy) {
    nlohmann::json float_row = nlohmann::json::array(), fixed_row = nlohmann::json::array();
    for (int dx = -4; dx <= 4; ++dx) {
      const Weights w = through_two_merges(plan, cx + dx, cy + dy, jx, jy);
      float_row.push_back(w.float_weight);
      fixed_row.push_back(w.fixed_weight);
      float_x[dx + 4] += w.float_weight;
      fixed_x[dx + 4] += w.fixed_weight;
      largest_difference = std::max(largest_difference, std::fabs(w.fixed_weight - w.float_weight));
    }
    float_rows.push_back(float_row);
    fixed_rows.push_back(fixed_row);
  }
  return {{"float", float_rows},
          {"fixed", fixed_rows},
          {"float_along_x", float_x},
          {"fixed_along_x", fixed_x},
          {"paper_along_x",
           {0.0, 1 / 16.0, 2 / 16.0, 3 / 16.0, 4 / 16.0, 3 / 16.0, 2 / 16.0, 1 / 16.0, 0.0}},
          {"largest_fixed_minus_float", largest_difference},
          {"accum_bits", hw::kDefaultFormats.accum_bits}};
}

}  // namespace erp::app
