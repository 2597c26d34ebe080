#pragma once

#include <array>
#include <string>
#include <vector>

#include "reference/vec3.h"
#include "reference/view.h"

namespace erp {

enum class Method { kEr, kUnder, kOver };
enum class Order { kBackToFront, kFrontToBack };

Method parse_method(const std::string& name);
Order parse_order(const std::string& name);
std::string method_name(Method m);
std::string order_name(Order o);

// The render frame: render axis p is volume index axis `axis[p]`, mirrored when `flip[p]`.
// It is chosen so that the eye is at z < 0 and looks towards +z (SPEC section 1).
struct AxisFrame {
  std::array<int, 3> axis{0, 1, 2};
  std::array<bool, 3> flip{false, false, false};

  Vec3 point_to_render(Vec3 index_point, const std::array<int, 3>& index_dims) const;
  Vec3 direction_to_render(Vec3 index_direction) const;
  std::array<int, 3> dims_to_render(const std::array<int, 3>& index_dims) const;
  // "+z" when slices are volume z slices visited in increasing z, "-x" for decreasing x, etc.
  std::string major_axis_name() const;
};

// Rays of one axis at a region's rear plane: ray k sits at offset + k, for k in [lo, hi].
struct Lattice {
  double offset = 0;
  int lo = 0, hi = -1;
  int count() const { return hi - lo + 1; }
};

// One exponential region (or, for under/over sampling, the single region spanning the volume).
// Positions are in render-frame index coordinates; depths are eye-depths (z + e).
struct Region {
  int index = 0;
  double z_front = 0, z_rear = 0;
  double depth = 0;                      // eye-depth of the plane where the lattice is spaced 1
  int slice_first = 0, slice_last = -1;  // sampled slices, inclusive (may be empty)
  Lattice x, y;
  // Ray j of region index-1 continues ray 2*j - shift of this region (the Bartlett centre).
  int continuation_shift_x = 0, continuation_shift_y = 0;
};

// In-volume rays of one slice: ray (kx, ky) for kx in [kx_lo, kx_hi], ky in [ky_lo, ky_hi].
struct SliceRays {
  int z = 0;
  int region = 0;
  double scale = 0;  // (z + e) / depth: ray spacing on this slice
  int kx_lo = 0, kx_hi = -1, ky_lo = 0, ky_hi = -1;
  long long columns() const { return kx_hi >= kx_lo ? kx_hi - kx_lo + 1 : 0; }
  long long rows() const { return ky_hi >= ky_lo ? ky_hi - ky_lo + 1 : 0; }
  long long samples() const { return columns() * rows(); }
};

// The baseplane image: pixel (i, j) is the ray crossing slice z = 0 at (x0 + i*dx, y0 + j*dy).
struct BaseplaneGeometry {
  double x0 = 0, y0 = 0, dx = 1, dy = 1;
  int nx = 0, ny = 0;
};

// Everything the renderer needs that depends on the view but not the data: computed once per
// frame on the host, from it the hardware's "register values" are later quantised.
struct RenderPlan {
  Method method = Method::kEr;
  AxisFrame frame;
  std::array<int, 3> dims{0, 0, 0};        // render frame
  std::array<double, 3> spacing{1, 1, 1};  // render frame
  Vec3 eye;                                // render-frame index coordinates, eye.z = -e
  double e = 0;
  std::vector<Region> regions;  // regions[i].index == i; index 0 is the front
  BaseplaneGeometry baseplane;

  int region_of_slice(int z) const;
  // Position of ray k of a lattice with offset `o` on a plane of the given scale.
  static double ray_position(double eye_coord, double offset, int k, double scale) {
    return eye_coord + (offset + k - eye_coord) * scale;
  }
  SliceRays slice_rays(int z) const;
  long long total_rays() const;  // sum of region window sizes
};

// Largest ray window erp allocates (oversampling with a near eye grows as N^4).
constexpr long long kMaxWindowRays = 64ll << 20;

// Builds the plan for a volume of `index_dims` voxels with `spacing`, seen by `camera`.
// Throws InputError for an eye inside the volume (or so close to a face that the regions would
// not fit) and for a window beyond kMaxWindowRays.
RenderPlan make_plan(const std::array<int, 3>& index_dims, const std::array<double, 3>& spacing,
                     const Camera& camera, Method method);

}  // namespace erp
