#include "reference/plan.h"

#include <algorithm>
#include <cmath>

#include "reference/error.h"

namespace erp {

Method parse_method(const std::string& name) {
  if (name == "er") return Method::kEr;
  if (name == "under") return Method::kUnder;
  if (name == "over") return Method::kOver;
  throw InputError("unknown method '" + name + "' (expected er, under or over)");
}

Order parse_order(const std::string& name) {
  if (name == "b2f") return Order::kBackToFront;
  if (name == "f2b") return Order::kFrontToBack;
  throw InputError("unknown order '" + name + "' (expected b2f or f2b)");
}

std::string method_name(Method m) {
  return m == Method::kEr ? "er" : (m == Method::kUnder ? "under" : "over");
}
std::string order_name(Order o) { return o == Order::kBackToFront ? "b2f" : "f2b"; }

Vec3 AxisFrame::point_to_render(Vec3 p, const std::array<int, 3>& index_dims) const {
  Vec3 r;
  for (int a = 0; a < 3; ++a) {
    const double c = p[axis[a]];
    r[a] = flip[a] ? (index_dims[axis[a]] - 1) - c : c;
  }
  return r;
}

Vec3 AxisFrame::direction_to_render(Vec3 d) const {
  Vec3 r;
  for (int a = 0; a < 3; ++a) r[a] = flip[a] ? -d[axis[a]] : d[axis[a]];
  return r;
}

std::array<int, 3> AxisFrame::dims_to_render(const std::array<int, 3>& index_dims) const {
  return {index_dims[axis[0]], index_dims[axis[1]], index_dims[axis[2]]};
}

std::string AxisFrame::major_axis_name() const {
  return std::string(flip[2] ? "-" : "+") + "xyz"[axis[2]];
}

int RenderPlan::region_of_slice(int z) const {
  for (const Region& r : regions) {
    if (z >= r.slice_first && z <= r.slice_last) return r.index;
  }
  return -1;
}

SliceRays RenderPlan::slice_rays(int z) const {
  SliceRays s;
  s.z = z;
  s.region = region_of_slice(z);
  if (s.region < 0) return s;
  const Region& r = regions[s.region];
  s.scale = (z + e) / r.depth;
  // Start from the closed-form bounds, then settle them with the very expression the sampler
  // evaluates, so counts and samples agree to the last ray.
  auto in_range = [&](const Lattice& lat, double eye_c, int n, int& lo, int& hi) {
    const double max_c = n - 1;
    const double a = (0 - eye_c) / s.scale + eye_c - lat.offset;
    const double b = (max_c - eye_c) / s.scale + eye_c - lat.offset;
    lo = std::max(lat.lo, static_cast<int>(std::floor(std::min(a, b))) - 1);
    hi = std::min(lat.hi, static_cast<int>(std::ceil(std::max(a, b))) + 1);
    auto inside = [&](int k) {
      const double p = ray_position(eye_c, lat.offset, k, s.scale);
      return p >= 0 && p <= max_c;
    };
    while (lo <= hi && !inside(lo)) ++lo;
    while (hi >= lo && !inside(hi)) --hi;
  };
  in_range(r.x, eye.x, dims[0], s.kx_lo, s.kx_hi);
  in_range(r.y, eye.y, dims[1], s.ky_lo, s.ky_hi);
  if (s.kx_lo > s.kx_hi || s.ky_lo > s.ky_hi) s.kx_hi = s.kx_lo - 1, s.ky_hi = s.ky_lo - 1;
  return s;
}

long long RenderPlan::total_rays() const {
  long long n = 0;
  for (const Region& r : regions) n += static_cast<long long>(r.x.count()) * r.y.count();
  return n;
}

namespace {

// Picks the render frame: among axes whose slab the eye is outside of, the one most parallel to
// the view direction; flipped so the eye is on the low side.
AxisFrame choose_frame(Vec3 eye, Vec3 forward, const std::array<int, 3>& dims) {
  int best = -1;
  double best_alignment = -1;
  for (int a = 0; a < 3; ++a) {
    const bool outside = eye[a] < 0 || eye[a] > dims[a] - 1;
    if (!outside) continue;
    const double alignment = std::fabs(forward[a]);
    if (alignment > best_alignment) best = a, best_alignment = alignment;
  }
  if (best < 0) {
    throw InputError("eye (" + std::to_string(eye.x) + ", " + std::to_string(eye.y) + ", " +
                     std::to_string(eye.z) +
                     ") in index units is inside the volume; place it outside along some axis");
  }
  AxisFrame f;
  const int u = (best + 1) % 3, v = (best + 2) % 3;
  // Keep the two in-plane axes in index order so the baseplane is not transposed needlessly.
  f.axis = {std::min(u, v), std::max(u, v), best};
  f.flip = {false, false, eye[best] > dims[best] - 1};
  return f;
}

// Lattice index range covering the projection of the box z in [z_lo, z_hi] (and the full x
// extent) onto the plane at eye-depth `depth`, plus one ray of filter margin on each side.
Lattice cover(double eye_c, double e, int n, double z_lo, double z_hi, double depth,
              double offset) {
  double lo = 1e300, hi = -1e300;
  for (double c : {0.0, static_cast<double>(n - 1)}) {
    for (double z : {z_lo, z_hi}) {
      const double p = eye_c + (c - eye_c) * depth / (z + e);
      lo = std::min(lo, p);
      hi = std::max(hi, p);
    }
  }
  Lattice l;
  l.offset = offset;
  l.lo = static_cast<int>(std::floor(lo - offset)) - 1;
  l.hi = static_cast<int>(std::ceil(hi - offset)) + 1;
  return l;
}

void check_window_size(const Region& r) {
  const long long rays = static_cast<long long>(r.x.count()) * r.y.count();
  if (rays > kMaxWindowRays) {
    throw InputError("ray window of " + std::to_string(r.x.count()) + "x" +
                     std::to_string(r.y.count()) + " rays exceeds the limit of " +
                     std::to_string(kMaxWindowRays) +
                     " (eye too close for this method; move it back or use --method er)");
  }
}

}  // namespace

RenderPlan make_plan(const std::array<int, 3>& index_dims, const std::array<double, 3>& spacing,
                     const Camera& camera, Method method) {
  RenderPlan plan;
  plan.method = method;
  // Geometry lives in index space: a physical point p is at index p / spacing.
  const Vec3 eye_index{camera.eye.x / spacing[0], camera.eye.y / spacing[1],
                       camera.eye.z / spacing[2]};
  const Vec3 forward_index{camera.forward.x / spacing[0], camera.forward.y / spacing[1],
                           camera.forward.z / spacing[2]};
  for (double c : {eye_index.x, eye_index.y, eye_index.z}) {
    if (!std::isfinite(c) || std::fabs(c) > 1e7) {
      throw InputError("eye position is not finite or absurdly far from the volume");
    }
  }
  plan.frame = choose_frame(eye_index, normalized(forward_index), index_dims);
  plan.dims = plan.frame.dims_to_render(index_dims);
  for (int a = 0; a < 3; ++a) plan.spacing[a] = spacing[plan.frame.axis[a]];
  plan.eye = plan.frame.point_to_render(eye_index, index_dims);
  plan.e = -plan.eye.z;
  const double e = plan.e;
  const int nx = plan.dims[0], ny = plan.dims[1], nz = plan.dims[2];
  const double last = nz - 1;
  if (!(e >= 1e-3)) {
    throw InputError("eye is within 0.001 voxel of the volume face; move it out a little");
  }

  if (method == Method::kEr) {
    int count = 1;
    while (e * (std::ldexp(1.0, count) - 1) < last) ++count;
    plan.regions.resize(count);
    for (int i = 0; i < count; ++i) {
      Region& r = plan.regions[i];
      r.index = i;
      r.z_front = e * (std::ldexp(1.0, i) - 1);
      r.z_rear = e * (std::ldexp(1.0, i + 1) - 1);
      r.depth = e * std::ldexp(1.0, i + 1);
      // A slice on a boundary belongs to the region behind it; the last region keeps its rear.
      r.slice_first = static_cast<int>(std::ceil(r.z_front));
      r.slice_last = i == count - 1 ? nz - 1 : static_cast<int>(std::ceil(r.z_rear)) - 1;
      r.slice_last = std::min(r.slice_last, nz - 1);
    }
    // Lattices from the back: the last region's rear sits on integers, every earlier one keeps
    // the rays of one parity, whose front positions are (eye + offset + k) / 2.
    double ox = 0, oy = 0;
    for (int i = count - 1; i >= 0; --i) {
      Region& r = plan.regions[i];
      r.x = cover(plan.eye.x, e, nx, r.z_front, last, r.depth, ox);
      r.y = cover(plan.eye.y, e, ny, r.z_front, last, r.depth, oy);
      check_window_size(r);
      const double tx = plan.eye.x + ox, ty = plan.eye.y + oy;
      r.continuation_shift_x = static_cast<int>(std::floor(tx));
      r.continuation_shift_y = static_cast<int>(std::floor(ty));
      ox = 0.5 * (tx - std::floor(tx));
      oy = 0.5 * (ty - std::floor(ty));
    }
  } else {
    // One region over all slices; ray density 1 at the front (under) or rear (over) slice.
    Region r;
    r.z_front = 0;
    r.z_rear = last;
    r.depth = method == Method::kUnder ? e : e + last;
    r.slice_first = 0;
    r.slice_last = nz - 1;
    r.x = cover(plan.eye.x, e, nx, 0, last, r.depth, 0);
    r.y = cover(plan.eye.y, e, ny, 0, last, r.depth, 0);
    check_window_size(r);
    plan.regions.push_back(r);
  }

  const Region& front = plan.regions[0];
  BaseplaneGeometry& b = plan.baseplane;
  const double to_base = e / front.depth;
  b.dx = b.dy = to_base;
  b.x0 = RenderPlan::ray_position(plan.eye.x, front.x.offset, front.x.lo, to_base);
  b.y0 = RenderPlan::ray_position(plan.eye.y, front.y.offset, front.y.lo, to_base);
  b.nx = front.x.count();
  b.ny = front.y.count();
  return plan;
}

}  // namespace erp
