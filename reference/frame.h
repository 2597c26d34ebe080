#pragma once

#include <chrono>

#include "reference/image.h"
#include "reference/renderer.h"
#include "reference/scene.h"

namespace erp {

struct FrameTimes {
  double prepare_s = 0;  // window + reorientation into the render frame
  double render_s = 0;   // slices, merges
  double warp_s = 0;
};

// What every model of a frame starts from: the camera, the plan and the volume in the render
// frame (windowed intensities).
struct FrameSetup {
  Camera camera;
  TransferFunction tf;
  RenderPlan plan;
  RenderVolume volume;
  double prepare_s = 0;
};
FrameSetup prepare_frame(const Scene& scene, const RenderOptions& options, ThreadPool& pool);

struct Frame {
  Camera camera;
  RenderResult result;
  Image image;
  FrameTimes times;
};

// One whole frame of the float reference: plan, render, warp.
Frame render_frame(const Scene& scene, const RenderOptions& options, ThreadPool& pool);

double seconds_since(std::chrono::steady_clock::time_point start);

}  // namespace erp
