#include "reference/frame.h"

#include <chrono>

#include "reference/warp.h"

namespace erp {
namespace {
double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}
}  // namespace

Frame render_frame(const Scene& scene, const RenderOptions& options, ThreadPool& pool) {
  Frame f;
  f.camera = make_camera(scene.view);
  const TransferFunction tf = TransferFunction::from_spec(scene.tf);
  const Volume& v = scene.volume;
  const RenderPlan plan = make_plan(v.dims, v.spacing, f.camera, options.method);
  auto t = std::chrono::steady_clock::now();
  const RenderVolume rv = to_render_frame(v, scene.window, plan.frame, pool);
  f.times.prepare_s = seconds_since(t);
  t = std::chrono::steady_clock::now();
  f.result = render_reference(rv, plan, f.camera, tf, options, pool);
  f.times.render_s = seconds_since(t);
  t = std::chrono::steady_clock::now();
  f.image = warp_to_image(f.result.baseplane, f.result.plan, f.camera, pool);
  f.times.warp_s = seconds_since(t);
  return f;
}

}  // namespace erp
