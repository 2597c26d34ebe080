#pragma once

#include <array>
#include <vector>

#include "reference/plan.h"
#include "reference/ray_buffer.h"
#include "reference/thread_pool.h"
#include "reference/transfer_function.h"
#include "reference/view.h"
#include "reference/volume.h"
#include "reference/warp.h"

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
  WarpFilter warp_filter = WarpFilter::kFootprintTent;  // baseplane to image (warp.h)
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

// The volume as the renderer reads it, in the render frame: the stored codes, and the window as
// a table from code to normalised intensity. A z-major view reads the volume's own bytes (the
// render frame is its layout, the slice order perhaps reversed); an x- or y-major view takes
// one cache-blocked transposed copy, in the stored type.
class RenderVolume {
 public:
  RenderVolume() = default;
  // The volume must outlive this (a z-major view reads its bytes in place).
  RenderVolume(const Volume& volume, Window window, const AxisFrame& frame, ThreadPool& pool);

  std::array<int, 3> dims{0, 0, 0};  // render frame
  // Slice z's intensities, dims[0] * dims[1] floats, x fastest.
  void slice(int z, float* out) const { slice_rows(z, 0, dims[1], out); }
  // Only rows [row_begin, row_end) of it, each at its place in `out` (a whole slice's plane).
  void slice_rows(int z, int row_begin, int row_end, float* out) const;
  float at(int x, int y, int z) const;
  // Slice z's stored codes, x fastest, for the golden model's words.
  const std::uint8_t* slice_bytes(int z) const;
  VoxelType type() const { return type_; }
  const std::vector<float>& table() const { return table_; }  // intensity per code - code_min

 private:
  VoxelType type_ = VoxelType::kUint8;
  const std::uint8_t* source_ = nullptr;               // the volume's own bytes (a z-major view)
  bool reversed_ = false;                              // slice z is the volume's nz - 1 - z
  UninitialisedLargeVector<std::uint8_t> transposed_;  // or the render frame's copy
  std::vector<float> table_;
};

// The floating-point ER-Perspective reference (and its under/over sampling comparators).
RenderResult render_reference(const RenderVolume& volume, const RenderPlan& plan,
                              const Camera& camera, const TransferFunction& tf,
                              const RenderOptions& options, ThreadPool& pool);

}  // namespace erp
