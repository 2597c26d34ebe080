#include "reference/stats.h"

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "reference/error.h"

namespace erp {

nlohmann::json plan_json(const RenderPlan& plan) {
  nlohmann::json regions = nlohmann::json::array();
  for (const Region& r : plan.regions) {
    regions.push_back({{"index", r.index},
                       {"z_front", r.z_front},
                       {"z_rear", r.z_rear},
                       {"lattice_depth", r.depth},
                       {"slices", {r.slice_first, r.slice_last}},
                       {"window", {r.x.count(), r.y.count()}},
                       {"window_first_ray", {r.x.lo, r.y.lo}},
                       {"lattice_offset", {r.x.offset, r.y.offset}}});
  }
  const BaseplaneGeometry& b = plan.baseplane;
  return {
      {"method", method_name(plan.method)},
      {"major_axis", plan.frame.major_axis_name()},
      {"render_axes", {plan.frame.axis[0], plan.frame.axis[1], plan.frame.axis[2]}},
      {"e", plan.e},
      {"eye_render_frame", {plan.eye.x, plan.eye.y, plan.eye.z}},
      {"render_dims", {plan.dims[0], plan.dims[1], plan.dims[2]}},
      {"regions", regions},
      {"baseplane", {{"size", {b.nx, b.ny}}, {"origin", {b.x0, b.y0}}, {"spacing", {b.dx, b.dy}}}},
      {"window_rays_total", plan.total_rays()}};
}

nlohmann::json samples_json(const RenderResult& result) {
  nlohmann::json slices = nlohmann::json::array();
  long long lo = -1, hi = 0;
  for (const SliceStat& s : result.slices) {
    slices.push_back({{"z", s.z},
                      {"region", s.region},
                      {"columns", s.columns},
                      {"rows", s.rows},
                      {"samples", s.samples}});
    lo = lo < 0 ? s.samples : std::min(lo, s.samples);
    hi = std::max(hi, s.samples);
  }
  return {{"per_slice", slices},
          {"total", result.samples},
          {"slices", result.slices.size()},
          {"min_per_slice", lo < 0 ? 0 : lo},
          {"max_per_slice", hi}};
}

void write_text(const std::string& path, const std::string& content) {
  const std::string temp = path + ".partial";
  {
    std::ofstream out(temp, std::ios::trunc);
    out << content;
    if (!out) {
      std::remove(temp.c_str());
      throw InputError("cannot write '" + path + "'");
    }
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    std::remove(temp.c_str());
    throw InputError("cannot move the finished file into place at '" + path + "'");
  }
}

void write_json(const std::string& path, const nlohmann::json& json) {
  write_text(path, json.dump(2) + "\n");
}

}  // namespace erp
