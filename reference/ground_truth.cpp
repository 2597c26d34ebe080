#include "reference/ground_truth.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>

#include "reference/error.h"
#include "reference/transfer_function.h"
#include "reference/view.h"

namespace erp {
namespace {

// Rays in index space (a physical point p is at index p / spacing) and the slice planes of the
// major axis m: plane k holds the voxel centres with index k along m; u and v are the other
// two axes.
struct Geometry {
  std::array<int, 3> dims{};
  std::array<double, 3> spacing{};
  Camera camera;
  Vec3 eye;  // index units
  int m = 2, u = 0, v = 1;
  bool increasing = true;

  Geometry(const Scene& scene, int major)
      : dims(scene.volume.dims), spacing(scene.volume.spacing), camera(make_camera(scene.view)) {
    eye = {camera.eye.x / spacing[0], camera.eye.y / spacing[1], camera.eye.z / spacing[2]};
    m = major;
    u = m == 0 ? 1 : 0;
    v = m == 2 ? 1 : 2;
    increasing = eye[m] < 0;
  }
  Vec3 direction(double px, double py) const {
    const Vec3 d = camera.pixel_direction(px, py);
    return {d.x / spacing[0], d.y / spacing[1], d.z / spacing[2]};
  }
  // Where the ray from the eye along d crosses plane k, in (u, v); false if it never does
  // (it points away from the volume along m).
  bool crossing(const Vec3& d, int k, double& pu, double& pv) const {
    if (increasing ? !(d[m] > 0) : !(d[m] < 0)) return false;
    const double t = (k - eye[m]) / d[m];
    pu = eye[u] + t * d[u];
    pv = eye[v] + t * d[v];
    return true;
  }
  bool inside(double pu, double pv) const {
    return pu >= 0 && pu <= dims[u] - 1 && pv >= 0 && pv <= dims[v] - 1;
  }
  int slice_count() const { return dims[m]; }
  // The n-th slice from the eye.
  int slice_at(int n) const { return increasing ? n : dims[m] - 1 - n; }
};

// A bilinear footprint inside a slice plane: voxel (i, j) and weights (fu, fv), the last cell
// taking the far edge, as the renderer's taps do.
struct Footprint {
  int i = 0, j = 0;
  float fu = 0, fv = 0;
};
Footprint footprint(double pu, double pv, int nu, int nv) {
  Footprint f;
  f.i = std::min(static_cast<int>(std::floor(pu)), nu - 2);
  f.j = std::min(static_cast<int>(std::floor(pv)), nv - 2);
  f.fu = static_cast<float>(pu - f.i);
  f.fv = static_cast<float>(pv - f.j);
  return f;
}

class Caster {
 public:
  Caster(const Scene& scene, const Geometry& g, const GroundTruthOptions& options, ThreadPool& pool)
      : g_(g), tf_(TransferFunction::from_spec(scene.tf)), options_(options) {
    const Volume& volume = scene.volume;
    const std::size_t plane = static_cast<std::size_t>(volume.dims[0]) * volume.dims[1];
    values_.resize(plane * volume.dims[2]);
    const RenderVolume stored(volume, scene.window, AxisFrame{}, pool);
    for (int z = 0; z < volume.dims[2]; ++z) stored.slice(z, &values_[z * plane]);
    stride_ = {1, static_cast<std::size_t>(volume.dims[0]), plane};
    for (int a = 0; a < 3; ++a) {
      for (int steps = 1; steps <= 2; ++steps) {
        inverse_step_[a][steps] = static_cast<float>(1.0 / (steps * volume.spacing[a]));
      }
    }
    const Vec3 light = normalized(-1.0 * g_.camera.forward);
    light_ = {static_cast<float>(light.x), static_cast<float>(light.y),
              static_cast<float>(light.z)};
  }

  // One ray front to back; adds its samples per slice to `per_slice`, and gives the slice
  // where its opacity first reaches 1/2 in `half_opaque_at` (-1 if it never does).
  Rgba cast(const Vec3& d, std::vector<long long>& per_slice, int& half_opaque_at) const {
    Rgba acc;
    half_opaque_at = -1;
    const int nu = g_.dims[g_.u], nv = g_.dims[g_.v];
    for (int n = 0; n < g_.slice_count(); ++n) {
      const int k = g_.slice_at(n);
      double pu = 0, pv = 0;
      if (!g_.crossing(d, k, pu, pv)) break;
      if (!g_.inside(pu, pv)) continue;
      ++per_slice[k];
      const Footprint f = footprint(pu, pv, nu, nv);
      const std::size_t at = k * stride_[g_.m] + f.i * stride_[g_.u] + f.j * stride_[g_.v];
      const float value = bilinear(
          f, [&](std::size_t i) { return values_[i]; }, at);
      const Rgba c = tf_.lookup(value);
      if (!(c.a > 0)) continue;  // composites to exactly what was there
      float shade = 1, highlight = 0;
      if (options_.shading == Shading::kPhong) {
        float gradient[3];
        for (int a = 0; a < 3; ++a) {
          gradient[a] = bilinear(
              f, [&](std::size_t i) { return central_difference(i, a); }, at);
        }
        const PhongParams& p = options_.phong;
        const float gx = gradient[0], gy = gradient[1], gz = gradient[2];
        const float length = std::sqrt(gx * gx + gy * gy + gz * gz);
        const float fade = std::min(1.0f, length / p.gradient_fade);
        const float ndotl =
            length > 0 ? std::fabs(gx * light_[0] + gy * light_[1] + gz * light_[2]) / length
                       : 0.0f;
        shade = p.ambient + p.diffuse * (ndotl + (1 - ndotl) * (1 - fade));
        highlight = p.specular * std::pow(ndotl, p.shininess) * fade;
      }
      const float t = 1 - acc.a;
      acc.r += t * std::min(1.0f, c.r * shade + highlight) * c.a;
      acc.g += t * std::min(1.0f, c.g * shade + highlight) * c.a;
      acc.b += t * std::min(1.0f, c.b * shade + highlight) * c.a;
      acc.a += t * c.a;
      if (half_opaque_at < 0 && acc.a >= 0.5f) half_opaque_at = k;
      if (acc.a >= 1.0f) break;  // nothing behind can show
    }
    return acc;
  }

 private:
  // Bilinear in the slice plane over the footprint whose first voxel is at flat index `at`.
  template <typename Read>
  float bilinear(const Footprint& f, Read read, std::size_t at) const {
    const std::size_t du = stride_[g_.u], dv = stride_[g_.v];
    const float v00 = read(at), v10 = read(at + du), v01 = read(at + dv), v11 = read(at + du + dv);
    const float top = v00 + f.fu * (v10 - v00), bottom = v01 + f.fu * (v11 - v01);
    return top + f.fv * (bottom - top);
  }
  // The gradient's component along axis a at the voxel with flat index i: a central
  // difference, one-sided at the volume's faces, in intensity per unit of spacing.
  float central_difference(std::size_t i, int a) const {
    const int n = g_.dims[a];
    const int c = static_cast<int>((i / stride_[a]) % static_cast<std::size_t>(n));
    const int lo = std::max(c - 1, 0), hi = std::min(c + 1, n - 1);
    const float after = values_[i + (hi - c) * stride_[a]];
    const float before = values_[i - (c - lo) * stride_[a]];
    return (after - before) * inverse_step_[a][hi - lo];
  }

  const Geometry& g_;
  TransferFunction tf_;
  const GroundTruthOptions& options_;
  std::vector<float> values_;  // intensities, x fastest
  std::array<std::size_t, 3> stride_{};
  float inverse_step_[3][3] = {};
  std::array<float, 3> light_{};
};

}  // namespace

int ground_truth_major_axis(const Scene& scene) {
  const Camera camera = make_camera(scene.view);
  const Volume& v = scene.volume;
  int best = -1;
  double best_alignment = -1;
  for (int a = 0; a < 3; ++a) {
    const double eye = camera.eye[a] / v.spacing[a];
    if (eye >= 0 && eye <= v.dims[a] - 1) continue;
    const double alignment = std::fabs(camera.forward[a] / v.spacing[a]);
    if (alignment > best_alignment) best = a, best_alignment = alignment;
  }
  if (best < 0) throw InputError("the eye is inside the volume; place it outside along some axis");
  return best;
}

int ground_truth_rays_per_pixel(const Scene& scene) {
  const Geometry g(scene, ground_truth_major_axis(scene));
  const int w = g.camera.width, h = g.camera.height;
  const int step = std::max(1, std::min(w, h) / 64);
  double widest = 0;  // the largest distance between neighbouring pixels' rays on a slice
  auto probe = [&](int px, int py) {
    const Vec3 d = g.direction(px, py), dx = g.direction(px + 1, py), dy = g.direction(px, py + 1);
    // The farthest slice this pixel's ray samples: rays spread with distance.
    for (int n = g.slice_count() - 1; n >= 0; --n) {
      const int k = g.slice_at(n);
      double u0, v0, u1, v1, u2, v2;
      if (!g.crossing(d, k, u0, v0) || !g.crossing(dx, k, u1, v1) || !g.crossing(dy, k, u2, v2))
        return;
      if (!g.inside(u0, v0)) continue;
      widest = std::max({widest, std::hypot(u1 - u0, v1 - v0), std::hypot(u2 - u0, v2 - v0)});
      return;
    }
  };
  for (int py = 0; py < h; py += step) {
    for (int px = 0; px < w; px += step) probe(px, py);
    probe(w - 1, py);
  }
  for (int px = 0; px < w; px += step) probe(px, h - 1);
  return std::max(1, static_cast<int>(std::ceil(2 * widest - 1e-9)));
}

GroundTruth render_ground_truth(const Scene& scene, const GroundTruthOptions& options,
                                ThreadPool& pool) {
  const auto start = std::chrono::steady_clock::now();
  GroundTruth out;
  const int major = ground_truth_major_axis(scene);
  const int k =
      options.rays_per_pixel > 0 ? options.rays_per_pixel : ground_truth_rays_per_pixel(scene);
  if (k > 64) {
    throw InputError("the reference needs " + std::to_string(k) +
                     " x that many rays per pixel for 2 rays per voxel; more than 64 is too "
                     "slow (use a larger image or --rays-per-pixel)");
  }
  const Geometry g(scene, major);
  const Caster caster(scene, g, options, pool);
  out.rays_per_pixel = k;
  out.major_axis = major;
  out.increasing = g.increasing;
  out.image = Image(g.camera.width, g.camera.height);
  out.depth_slice.assign(static_cast<std::size_t>(g.camera.width) * g.camera.height, -1.0f);
  std::vector<std::vector<long long>> per_slice(
      pool.size(), std::vector<long long>(static_cast<std::size_t>(g.slice_count()), 0));
  std::atomic<long long> rows_done{0};
  auto last_report = std::chrono::steady_clock::now();
  pool.parallel_for(g.camera.height, [&](long long y0, long long y1, int worker) {
    for (long long py = y0; py < y1; ++py) {
      for (int px = 0; px < g.camera.width; ++px) {
        double sum[4] = {0, 0, 0, 0}, depth_sum = 0;
        int depth_rays = 0;
        for (int j = 0; j < k; ++j) {
          for (int i = 0; i < k; ++i) {
            // Sub-pixel ray (i, j) of K x K, evenly spread over the pixel.
            const Vec3 d = g.direction(px - 0.5 + (i + 0.5) / k,
                                       static_cast<double>(py) - 0.5 + (j + 0.5) / k);
            int half_opaque_at = -1;
            const Rgba c = caster.cast(d, per_slice[worker], half_opaque_at);
            sum[0] += c.r, sum[1] += c.g, sum[2] += c.b, sum[3] += c.a;
            if (half_opaque_at >= 0) depth_sum += half_opaque_at, ++depth_rays;
          }
        }
        float* p = out.image.pixel(px, static_cast<int>(py));
        for (int c = 0; c < 4; ++c) p[c] = static_cast<float>(sum[c] / (k * k));
        if (depth_rays > 0) {
          out.depth_slice[static_cast<std::size_t>(py) * g.camera.width + px] =
              static_cast<float>(depth_sum / depth_rays);
        }
      }
      const long long done = ++rows_done;
      if (worker == 0 && options.progress) {
        const auto now = std::chrono::steady_clock::now();
        if (now - last_report > std::chrono::seconds(1)) {
          last_report = now;
          options.progress(static_cast<double>(done) / g.camera.height);
        }
      }
    }
  });
  out.samples_per_slice.assign(static_cast<std::size_t>(g.slice_count()), 0);
  for (const auto& counts : per_slice) {
    for (std::size_t s = 0; s < counts.size(); ++s) out.samples_per_slice[s] += counts[s];
  }
  for (long long s : out.samples_per_slice) out.samples += s;
  out.rays = static_cast<long long>(g.camera.width) * g.camera.height * k * k;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace erp
