#pragma once

#include "reference/plan.h"
#include "reference/view.h"

namespace erp::test {

inline Camera camera_at(Vec3 eye, Vec3 look_at, double fov = 60, int size = 64,
                        Vec3 up = {0, -1, 0}) {
  ViewSpec v;
  v.eye = eye;
  v.look_at = look_at;
  v.up = up;
  v.fov_deg = fov;
  v.width = v.height = size;
  return make_camera(v);
}

inline RenderPlan plan_for(int n, Vec3 eye, Method method = Method::kEr) {
  const double c = 0.5 * (n - 1);
  return make_plan({n, n, n}, {1, 1, 1}, camera_at(eye, {c, c, c}), method);
}

}  // namespace erp::test
