#pragma once

#include "reference/image.h"
#include "reference/renderer.h"
#include "reference/scene.h"

namespace erp {

struct FrameTimes {
  double prepare_s = 0;  // window + reorientation into the render frame
  double render_s = 0;   // slices, merges
  double warp_s = 0;
};

struct Frame {
  Camera camera;
  RenderResult result;
  Image image;
  FrameTimes times;
};

// One whole frame of the float reference: plan, render, warp.
Frame render_frame(const Scene& scene, const RenderOptions& options, ThreadPool& pool);

}  // namespace erp
