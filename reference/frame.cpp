#include "reference/frame.h"

#include <chrono>

#include "reference/warp.h"

namespace erp {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

FrameSetup prepare_frame(const Scene& scene, const RenderOptions& options, ThreadPool& pool) {
  const auto start = std::chrono::steady_clock::now();
  const Camera camera = make_camera(scene.view);
  TransferFunction tf = TransferFunction::from_spec(scene.tf);
  const Volume& v = scene.volume;
  RenderPlan plan = make_plan(v.dims, v.spacing, camera, options.method);
  RenderVolume volume(v, scene.window, plan.frame, pool);
  return {camera, std::move(tf), std::move(plan), std::move(volume), seconds_since(start)};
}

Frame render_frame(const Scene& scene, const RenderOptions& options, ThreadPool& pool) {
  const FrameSetup setup = prepare_frame(scene, options, pool);
  Frame f;
  f.camera = setup.camera;
  f.times.prepare_s = setup.prepare_s;
  auto t = std::chrono::steady_clock::now();
  f.result = render_reference(setup.volume, setup.plan, f.camera, setup.tf, options, pool);
  f.times.render_s = seconds_since(t);
  t = std::chrono::steady_clock::now();
  f.image = warp_to_image(f.result.baseplane, f.result.plan, f.camera, pool, options.warp_filter);
  f.times.warp_s = seconds_since(t);
  return f;
}

}  // namespace erp
