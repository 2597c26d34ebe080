#pragma once

#include <array>
#include <vector>

#include "reference/plan.h"
#include "reference/ray_buffer.h"
#include "reference/thread_pool.h"
#include "reference/transfer_function.h"
#include "reference/view.h"
#include "reference/volume.h"

namespace erp {

enum class Shading { kNone, kPhong };
Shading parse_shading(const std::string& name);

// Phong with a headlight (light and viewer along the view direction), two-sided, applied to the
// transfer function's colour; normals from central-difference gradients in physical units
// (normalised intensity per unit of spacing). Below `gradient_fade` the shading fades towards
// "facing the light" in proportion to the gradient's length.
struct PhongParams {
  float ambient = 0.25f, diffuse = 0.7f, specular = 0.3f, shininess = 24.0f;
  float gradient_fade = 0.02f;
};

struct RenderOptions {
  Method method = Method::kEr;
  Order order = Order::kBackToFront;
  Shading shading = Shading::kPhong;
  PhongParams phong;
  // Front to back: a ray whose accumulated opacity reaches this stops sampling.
  float termination_opacity = 0.99f;
};

struct SliceStat {
  int z = 0, region = 0;
  long long columns = 0, rows = 0;  // in-volume rays per row and per column of the slice
  long long samples = 0;            // samples taken (fewer than columns*rows after termination)
};

struct RenderResult {
  RenderPlan plan;
  RayBuffer baseplane;            // region 0's window on slice 0 (the single region for under/over)
  std::vector<SliceStat> slices;  // in processing order
  long long samples = 0;
};

// The volume as the renderer reads it: normalised intensities in the render frame.
struct RenderVolume {
  std::array<int, 3> dims{0, 0, 0};
  std::vector<float> values;  // x fastest
  float at(int x, int y, int z) const {
    return values[(static_cast<std::size_t>(z) * dims[1] + y) * dims[0] + x];
  }
};
// Windows and reorients the volume in one pass (per frame: the orientation depends on the eye).
RenderVolume to_render_frame(const Volume& volume, Window window, const AxisFrame& frame,
                             ThreadPool& pool);

// The floating-point ER-Perspective reference (and its under/over sampling comparators).
RenderResult render_reference(const RenderVolume& volume, const RenderPlan& plan,
                              const Camera& camera, const TransferFunction& tf,
                              const RenderOptions& options, ThreadPool& pool);

}  // namespace erp
