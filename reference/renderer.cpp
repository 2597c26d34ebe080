#include "reference/renderer.h"

#include <algorithm>
#include <cmath>

#include "reference/error.h"

namespace erp {

Shading parse_shading(const std::string& name) {
  if (name == "phong") return Shading::kPhong;
  if (name == "none") return Shading::kNone;
  throw InputError("unknown shading '" + name + "' (expected phong or none)");
}

RenderVolume to_render_frame(const Volume& volume, Window window, const AxisFrame& frame,
                             ThreadPool& pool) {
  check_window(window);
  RenderVolume v;
  const std::array<int, 3>& index_dims = volume.dims;
  v.dims = frame.dims_to_render(index_dims);
  v.values.resize(volume.values.size());
  // Stride of each render axis in the index-space array, and where render index 0 starts.
  const std::array<long long, 3> index_stride{
      1, index_dims[0], static_cast<long long>(index_dims[0]) * index_dims[1]};
  std::array<long long, 3> stride{};
  long long origin = 0;
  for (int p = 0; p < 3; ++p) {
    const int a = frame.axis[p];
    stride[p] = frame.flip[p] ? -index_stride[a] : index_stride[a];
    if (frame.flip[p]) origin += (index_dims[a] - 1) * index_stride[a];
  }
  const float* in = volume.values.data();
  pool.parallel_for(v.dims[2], [&](long long z0, long long z1, int) {
    for (long long z = z0; z < z1; ++z) {
      std::size_t out = static_cast<std::size_t>(z) * v.dims[1] * v.dims[0];
      for (int y = 0; y < v.dims[1]; ++y) {
        long long src = origin + z * stride[2] + y * stride[1];
        for (int x = 0; x < v.dims[0]; ++x, src += stride[0]) {
          v.values[out++] = windowed(in[src], window);
        }
      }
    }
  });
  return v;
}

namespace {

// Per-slice tables the inner loop reads: for each in-volume ray coordinate, the lower voxel and
// the bilinear fraction.
struct AxisTaps {
  std::vector<int> index;
  std::vector<float> frac;
};

AxisTaps axis_taps(double eye_c, const Lattice& lat, int lo, int hi, double scale, int n) {
  AxisTaps t;
  for (int k = lo; k <= hi; ++k) {
    const double p = RenderPlan::ray_position(eye_c, lat.offset, k, scale);
    const int i = std::min(static_cast<int>(p), n - 2);  // p == n-1 interpolates with fraction 1
    t.index.push_back(i);
    t.frac.push_back(static_cast<float>(p - i));
  }
  return t;
}

// Central-difference gradient of slice z, in physical units per render axis.
struct GradientSlice {
  std::vector<float> gx, gy, gz;
};

void compute_gradients(const RenderVolume& v, const std::array<double, 3>& spacing, int z,
                       GradientSlice& g, ThreadPool& pool) {
  const int nx = v.dims[0], ny = v.dims[1], nz = v.dims[2];
  const std::size_t n = static_cast<std::size_t>(nx) * ny;
  g.gx.resize(n), g.gy.resize(n), g.gz.resize(n);
  const int z0 = std::max(z - 1, 0), z1 = std::min(z + 1, nz - 1);
  const float sz = static_cast<float>(1.0 / ((z1 - z0) * spacing[2]));
  pool.parallel_for(ny, [&](long long y_begin, long long y_end, int) {
    for (int y = static_cast<int>(y_begin); y < y_end; ++y) {
      const int y0 = std::max(y - 1, 0), y1 = std::min(y + 1, ny - 1);
      const float sy = static_cast<float>(1.0 / ((y1 - y0) * spacing[1]));
      for (int x = 0; x < nx; ++x) {
        const int x0 = std::max(x - 1, 0), x1 = std::min(x + 1, nx - 1);
        const std::size_t i = static_cast<std::size_t>(y) * nx + x;
        g.gx[i] =
            (v.at(x1, y, z) - v.at(x0, y, z)) * static_cast<float>(1.0 / ((x1 - x0) * spacing[0]));
        g.gy[i] = (v.at(x, y1, z) - v.at(x, y0, z)) * sy;
        g.gz[i] = (v.at(x, y, z1) - v.at(x, y, z0)) * sz;
      }
    }
  });
}

inline float bilerp(const float* s, std::size_t stride, float fx, float fy) {
  const float top = s[0] + fx * (s[1] - s[0]);
  const float bottom = s[stride] + fx * (s[stride + 1] - s[stride]);
  return top + fy * (bottom - top);
}

class SliceRenderer {
 public:
  SliceRenderer(const RenderVolume& v, const RenderPlan& plan, const Camera& camera,
                const TransferFunction& tf, const RenderOptions& options, ThreadPool& pool)
      : v_(v), plan_(plan), tf_(tf), options_(options), pool_(pool) {
    light_ = normalized(plan.frame.direction_to_render(-1.0 * camera.forward));
    per_thread_samples_.resize(pool.size());
  }

  // Samples slice z into `buffer` (region's window). Back to front composites each sample in
  // front of the partial ray; front to back accumulates the region's own part behind what the
  // ray already holds, and skips rays whose opacity, with what lies in front of the region
  // (`inherited`), has reached the termination opacity.
  SliceStat sample_slice(int z, RayBuffer& buffer, const RayBuffer* inherited) {
    const SliceRays s = plan_.slice_rays(z);
    SliceStat stat{z, s.region, s.columns(), s.rows(), 0};
    if (s.samples() == 0) return stat;
    const Region& r = plan_.regions[s.region];
    const int nx = v_.dims[0], ny = v_.dims[1];
    const AxisTaps tx = axis_taps(plan_.eye.x, r.x, s.kx_lo, s.kx_hi, s.scale, nx);
    const AxisTaps ty = axis_taps(plan_.eye.y, r.y, s.ky_lo, s.ky_hi, s.scale, ny);
    const bool phong = options_.shading == Shading::kPhong;
    if (phong) compute_gradients(v_, plan_.spacing, z, gradients_, pool_);
    const float* slice = &v_.values[static_cast<std::size_t>(z) * nx * ny];
    const std::size_t stride = static_cast<std::size_t>(nx);
    const PhongParams& ph = options_.phong;
    const float lx = static_cast<float>(light_.x), ly = static_cast<float>(light_.y),
                lz = static_cast<float>(light_.z);
    const bool f2b = inherited != nullptr;
    const float stop = options_.termination_opacity;
    std::fill(per_thread_samples_.begin(), per_thread_samples_.end(), 0);

    pool_.parallel_for(s.rows(), [&](long long row_begin, long long row_end, int worker) {
      long long taken = 0;
      for (long long row = row_begin; row < row_end; ++row) {
        const int ky = s.ky_lo + static_cast<int>(row);
        const std::size_t yoff = static_cast<std::size_t>(ty.index[row]) * stride;
        const float fy = ty.frac[row];
        Rgba* out = &buffer.at_local(s.kx_lo - buffer.x.lo, ky - buffer.y.lo);
        const Rgba* front =
            f2b ? &inherited->at_local(s.kx_lo - buffer.x.lo, ky - buffer.y.lo) : nullptr;
        for (std::size_t c = 0; c < tx.index.size(); ++c) {
          if (f2b && front[c].a + (1 - front[c].a) * out[c].a >= stop) continue;
          ++taken;
          const std::size_t base = yoff + static_cast<std::size_t>(tx.index[c]);
          const float fx = tx.frac[c];
          const Rgba sample = tf_.lookup(bilerp(slice + base, stride, fx, fy));
          if (sample.a <= 0) continue;
          float shade = 1, highlight = 0;
          if (phong) {
            const float gx = bilerp(&gradients_.gx[base], stride, fx, fy);
            const float gy = bilerp(&gradients_.gy[base], stride, fx, fy);
            const float gz = bilerp(&gradients_.gz[base], stride, fx, fy);
            // Shading fades in with the gradient's length: where it is too small to have a
            // direction (flat interiors, quantisation noise) the sample is lit as facing the
            // light, and the blend keeps the result continuous in the gradient.
            const float length = std::sqrt(gx * gx + gy * gy + gz * gz);
            const float fade = std::min(1.0f, length / ph.gradient_fade);
            const float ndotl = length > 0 ? std::fabs(gx * lx + gy * ly + gz * lz) / length : 0.0f;
            const float facing = ndotl + (1 - ndotl) * (1 - fade);
            shade = ph.ambient + ph.diffuse * facing;
            highlight = ph.specular * std::pow(ndotl, ph.shininess) * fade;
          }
          const float a = sample.a;
          const float cr = std::min(1.0f, sample.r * shade + highlight) * a;
          const float cg = std::min(1.0f, sample.g * shade + highlight) * a;
          const float cb = std::min(1.0f, sample.b * shade + highlight) * a;
          Rgba& acc = out[c];
          if (!f2b) {
            const float t = 1 - a;
            acc = {cr + t * acc.r, cg + t * acc.g, cb + t * acc.b, a + t * acc.a};
          } else {
            const float t = 1 - acc.a;
            acc.r += t * cr, acc.g += t * cg, acc.b += t * cb, acc.a += t * a;
          }
        }
      }
      per_thread_samples_[worker] += taken;
    });
    for (long long n : per_thread_samples_) stat.samples += n;
    return stat;
  }

 private:
  const RenderVolume& v_;
  const RenderPlan& plan_;
  const TransferFunction& tf_;
  const RenderOptions& options_;
  ThreadPool& pool_;
  Vec3 light_;
  GradientSlice gradients_;
  std::vector<long long> per_thread_samples_;
};

}  // namespace

RenderResult render_reference(const RenderVolume& volume, const RenderPlan& plan,
                              const Camera& camera, const TransferFunction& tf,
                              const RenderOptions& options, ThreadPool& pool) {
  RenderResult result;
  result.plan = plan;
  SliceRenderer slices(volume, plan, camera, tf, options, pool);
  const int count = static_cast<int>(plan.regions.size());
  auto record = [&](const SliceStat& s) {
    result.slices.push_back(s);
    result.samples += s.samples;
  };

  if (options.order == Order::kBackToFront) {
    RayBuffer buffer;
    for (int i = count - 1; i >= 0; --i) {
      const Region& r = plan.regions[i];
      buffer =
          i == count - 1 ? RayBuffer(r.x, r.y) : bartlett_merge(buffer, plan.regions[i + 1], r);
      for (int z = r.slice_last; z >= r.slice_first; --z)
        record(slices.sample_slice(z, buffer, nullptr));
    }
    result.baseplane = std::move(buffer);
    return result;
  }

  // Front to back: each region composites its own part of every ray; the opacity in front of
  // the region travels with the rays, split at each boundary, and only decides early
  // termination. The parts are then combined from the back, each region over the Bartlett
  // merge of the ones behind it, which is the back-to-front result whenever no ray stopped.
  std::vector<RayBuffer> own(count);
  RayBuffer in_front;
  for (int i = 0; i < count; ++i) {
    const Region& r = plan.regions[i];
    in_front = i == 0 ? RayBuffer(r.x, r.y) : bilinear_split(in_front, r);
    own[i] = RayBuffer(r.x, r.y);
    for (int z = r.slice_first; z <= r.slice_last; ++z) {
      record(slices.sample_slice(z, own[i], &in_front));
    }
    for (std::size_t k = 0; k < in_front.rays.size(); ++k) {
      float& o = in_front.rays[k].a;
      o += (1 - o) * own[i].rays[k].a;
    }
  }
  for (int i = count - 1; i >= 1; --i) {
    const RayBuffer behind = bartlett_merge(own[i], plan.regions[i], plan.regions[i - 1]);
    for (std::size_t k = 0; k < behind.rays.size(); ++k) {
      Rgba& a = own[i - 1].rays[k];
      const Rgba& b = behind.rays[k];
      const float t = 1 - a.a;
      a = {a.r + t * b.r, a.g + t * b.g, a.b + t * b.b, a.a + t * b.a};
    }
  }
  result.baseplane = std::move(own[0]);
  return result;
}

}  // namespace erp
