#include "reference/warp.h"

#include <algorithm>
#include <cmath>

#include "reference/error.h"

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

WarpFilter parse_warp_filter(const std::string& name) {
  if (name == "footprint") return WarpFilter::kFootprintTent;
  if (name == "bilinear") return WarpFilter::kBilinear;
  if (name == "gaussian") return WarpFilter::kGaussian;
  throw InputError("unknown warp filter '" + name + "' (expected footprint, bilinear or gaussian)");
}

const char* warp_filter_name(WarpFilter filter) {
  switch (filter) {
    case WarpFilter::kBilinear:
      return "bilinear";
    case WarpFilter::kGaussian:
      return "gaussian";
    default:
      return "footprint";
  }
}

Image warp_to_image(const RayBuffer& baseplane, const RenderPlan& plan, const Camera& cam,
                    ThreadPool& pool, WarpFilter filter) {
  const Homography h = baseplane_homography(plan, cam);
  // Cleared row by row by the thread that warps it: a pixel no ray reaches stays empty.
  Image image = Image::unset(cam.width, cam.height);
  const int nx = baseplane.nx(), ny = baseplane.ny();
  const bool gaussian = filter == WarpFilter::kGaussian;
  pool.parallel_for(cam.height, [&](long long y0, long long y1, int) {
    for (long long py = y0; py < y1; ++py) {
      std::fill_n(image.pixel(0, static_cast<int>(py)), 4 * cam.width, 0.0f);
      for (int px = 0; px < cam.width; ++px) {
        // The homography maps pixel index (px, py) to its centre's ray, as
        // Camera::pixel_direction does; px + 1/2 here would shift the image by half a pixel.
        const double u = px, v = static_cast<double>(py);
        const double w = h[6] * u + h[7] * v + h[8];
        if (!(w > 0)) continue;
        const double bi = (h[0] * u + h[1] * v + h[2]) / w;
        const double bj = (h[3] * u + h[4] * v + h[5]) / w;
        // The pixel's footprint on the baseplane, from the homography's Jacobian.
        double rx = 1, ry = 1;
        if (filter != WarpFilter::kBilinear) {
          const double di_du = (h[0] - bi * h[6]) / w, di_dv = (h[1] - bi * h[7]) / w;
          const double dj_du = (h[3] - bj * h[6]) / w, dj_dv = (h[4] - bj * h[7]) / w;
          rx = std::max(1.0, std::max(std::fabs(di_du), std::fabs(di_dv)));
          ry = std::max(1.0, std::max(std::fabs(dj_du), std::fabs(dj_dv)));
        }
        if (rx > 64 || ry > 64) continue;  // a grazing ray; nothing sensible to gather
        // Support: the tent's radius, or 3 sigma of the Gaussian (sigma = radius / 2).
        const double sx = gaussian ? 1.5 * rx : rx, sy = gaussian ? 1.5 * ry : ry;
        if (!(bi > -sx && bj > -sy && bi < nx - 1 + sx && bj < ny - 1 + sy)) continue;
        const int i0 = static_cast<int>(std::floor(bi - sx)) + 1;
        const int i1 = static_cast<int>(std::ceil(bi + sx)) - 1;
        const int j0 = static_cast<int>(std::floor(bj - sy)) + 1;
        const int j1 = static_cast<int>(std::ceil(bj + sy)) - 1;
        auto weight = [gaussian](double d, double r) {
          if (!gaussian) return 1 - std::fabs(d) / r;
          const double sigma = 0.5 * r;
          return std::exp(-d * d / (2 * sigma * sigma));
        };
        double acc[4] = {0, 0, 0, 0};
        double total = 0;
        for (int j = j0; j <= j1; ++j) {
          const double wy = weight(j - bj, ry);
          if (wy <= 0) continue;
          for (int i = i0; i <= i1; ++i) {
            const double wx = weight(i - bi, rx);
            if (wx <= 0) continue;
            const double wt = wx * wy;
            total += wt;  // taps off the baseplane count, as empty rays
            if (i < 0 || j < 0 || i >= nx || j >= ny) continue;
            const Rgba& r = baseplane.at_local(i, j);
            acc[0] += wt * r.r, acc[1] += wt * r.g, acc[2] += wt * r.b, acc[3] += wt * r.a;
          }
        }
        if (!(total > 0)) continue;
        float* out = image.pixel(px, static_cast<int>(py));
        for (int c = 0; c < 4; ++c) out[c] = static_cast<float>(acc[c] / total);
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
