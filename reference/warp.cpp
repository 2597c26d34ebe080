#include "reference/warp.h"

#include <cmath>

namespace erp {
namespace {

using Mat3 = std::array<double, 9>;

Mat3 multiply(const Mat3& a, const Mat3& b) {
  Mat3 c{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      for (int k = 0; k < 3; ++k) c[i * 3 + j] += a[i * 3 + k] * b[k * 3 + j];
    }
  }
  return c;
}

}  // namespace

Homography baseplane_homography(const RenderPlan& plan, const Camera& cam) {
  // Pixel -> physical ray direction (columns: d/dpx, d/dpy, constant term).
  const double k = cam.tan_half_fov / (0.5 * cam.height);
  const Vec3 c0 = k * cam.right, c1 = k * cam.down;
  const Vec3 c2 = cam.forward + (k * (0.5 - 0.5 * cam.width)) * cam.right +
                  (k * (0.5 - 0.5 * cam.height)) * cam.down;
  // Physical -> index (divide by spacing) -> render frame (permute, flip): apply to each column.
  std::array<double, 3> index_spacing{};
  for (int p = 0; p < 3; ++p) index_spacing[plan.frame.axis[p]] = plan.spacing[p];
  auto column = [&](Vec3 d) {
    const Vec3 idx{d.x / index_spacing[0], d.y / index_spacing[1], d.z / index_spacing[2]};
    return plan.frame.direction_to_render(idx);
  };
  const Vec3 r0 = column(c0), r1 = column(c1), r2 = column(c2);
  const Mat3 dir{r0.x, r1.x, r2.x, r0.y, r1.y, r2.y, r0.z, r1.z, r2.z};
  // Ray from the eye meets z = 0 at eye.xy + e * d.xy / d.z.
  const double e = plan.e;
  const Mat3 meet{e, 0, plan.eye.x, 0, e, plan.eye.y, 0, 0, 1};
  const BaseplaneGeometry& b = plan.baseplane;
  const Mat3 to_pixel{1 / b.dx, 0, -b.x0 / b.dx, 0, 1 / b.dy, -b.y0 / b.dy, 0, 0, 1};
  return multiply(to_pixel, multiply(meet, dir));
}

Image warp_to_image(const RayBuffer& baseplane, const RenderPlan& plan, const Camera& cam,
                    ThreadPool& pool) {
  const Homography h = baseplane_homography(plan, cam);
  Image image(cam.width, cam.height);
  const int nx = baseplane.nx(), ny = baseplane.ny();
  auto fetch = [&](int i, int j) -> const Rgba* {
    if (i < 0 || j < 0 || i >= nx || j >= ny) return nullptr;
    return &baseplane.at_local(i, j);
  };
  pool.parallel_for(cam.height, [&](long long y0, long long y1, int) {
    for (long long py = y0; py < y1; ++py) {
      for (int px = 0; px < cam.width; ++px) {
        const double u = px + 0.5, v = static_cast<double>(py) + 0.5;
        const double w = h[6] * u + h[7] * v + h[8];
        if (!(w > 0)) continue;
        const double bi = (h[0] * u + h[1] * v + h[2]) / w;
        const double bj = (h[3] * u + h[4] * v + h[5]) / w;
        if (!(bi > -1 && bj > -1 && bi < nx && bj < ny)) continue;
        const int i = static_cast<int>(std::floor(bi)), j = static_cast<int>(std::floor(bj));
        const float fx = static_cast<float>(bi - i), fy = static_cast<float>(bj - j);
        const float wts[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
        const Rgba* taps[4] = {fetch(i, j), fetch(i + 1, j), fetch(i, j + 1), fetch(i + 1, j + 1)};
        float* out = image.pixel(px, static_cast<int>(py));
        for (int t = 0; t < 4; ++t) {
          if (!taps[t]) continue;
          out[0] += wts[t] * taps[t]->r;
          out[1] += wts[t] * taps[t]->g;
          out[2] += wts[t] * taps[t]->b;
          out[3] += wts[t] * taps[t]->a;
        }
      }
    }
  });
  return image;
}

Image baseplane_image(const RayBuffer& baseplane) {
  Image image(baseplane.nx(), baseplane.ny());
  for (int j = 0; j < baseplane.ny(); ++j) {
    for (int i = 0; i < baseplane.nx(); ++i) {
      const Rgba& r = baseplane.at_local(i, j);
      float* p = image.pixel(i, j);
      p[0] = r.r, p[1] = r.g, p[2] = r.b, p[3] = r.a;
    }
  }
  return image;
}

}  // namespace erp
