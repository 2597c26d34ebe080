#include "reference/renderer.h"

#include <algorithm>
#include <cmath>

#include "reference/error.h"
#include "reference/sample_kernels.h"

namespace erp {

Shading parse_shading(const std::string& name) {
  if (name == "phong") return Shading::kPhong;
  if (name == "none") return Shading::kNone;
  throw InputError("unknown shading '" + name + "' (expected phong or none)");
}

RenderVolume::RenderVolume(const Volume& volume, Window window, const AxisFrame& frame,
                           ThreadPool& pool) {
  check_window(window);
  type_ = volume.type;
  dims = frame.dims_to_render(volume.dims);
  table_ = window_table(volume, window);
  const bool z_major =
      frame.axis == std::array<int, 3>{0, 1, 2} && !frame.flip[0] && !frame.flip[1];
  if (z_major) {
    source_ = volume.bytes.data();
    reversed_ = frame.flip[2];
    return;
  }
  // One transposed copy in the stored type, tile by tile so each tile's source lines stay in
  // cache: render (x, y, z) reads index offset origin + x*stride[0] + y*stride[1] + z*stride[2].
  const std::array<int, 3>& index_dims = volume.dims;
  const std::array<long long, 3> index_stride{
      1, index_dims[0], static_cast<long long>(index_dims[0]) * index_dims[1]};
  std::array<long long, 3> stride{};
  long long origin = 0;
  for (int p = 0; p < 3; ++p) {
    const int a = frame.axis[p];
    stride[p] = frame.flip[p] ? -index_stride[a] : index_stride[a];
    if (frame.flip[p]) origin += (index_dims[a] - 1) * index_stride[a];
  }
  const std::size_t b = voxel_bytes(type_);
  transposed_.resize(volume.bytes.size());
  const int nx = dims[0], ny = dims[1], nz = dims[2];
  constexpr int kTile = 16;
  const int tiles_z = (nz + kTile - 1) / kTile;
  auto copy_tiles = [&](auto voxel) {
    using T = decltype(voxel);
    const T* in = reinterpret_cast<const T*>(volume.bytes.data());
    T* out = reinterpret_cast<T*>(transposed_.data());
    pool.parallel_for(tiles_z, [&](long long t0, long long t1, int) {
      for (int tz = static_cast<int>(t0) * kTile; tz < t1 * kTile && tz < nz; tz += kTile) {
        for (int ty = 0; ty < ny; ty += kTile) {
          for (int tx = 0; tx < nx; tx += kTile) {
            for (int z = tz; z < std::min(nz, tz + kTile); ++z) {
              for (int y = ty; y < std::min(ny, ty + kTile); ++y) {
                long long src = origin + z * stride[2] + y * stride[1] + tx * stride[0];
                T* dst = out + (static_cast<std::size_t>(z) * ny + y) * nx + tx;
                for (int x = tx; x < std::min(nx, tx + kTile); ++x, src += stride[0])
                  *dst++ = in[src];
              }
            }
          }
        }
      }
    });
  };
  if (b == 1) {
    copy_tiles(std::uint8_t{});
  } else {
    copy_tiles(std::uint16_t{});
  }
}

const std::uint8_t* RenderVolume::slice_bytes(int z) const {
  const int k = reversed_ ? dims[2] - 1 - z : z;
  const std::uint8_t* data = transposed_.empty() ? source_ : transposed_.data();
  return data + static_cast<std::size_t>(k) * dims[0] * dims[1] * voxel_bytes(type_);
}

void RenderVolume::slice(int z, float* out, ThreadPool* pool, ThreadPool::Balance* balance) const {
  const std::size_t row = static_cast<std::size_t>(dims[0]);
  const float* table = table_.data() - code_min(type_);
  const std::uint8_t* bytes = slice_bytes(z);
  auto convert = [&](auto code, std::size_t begin, std::size_t end) {
    const auto* codes = reinterpret_cast<const decltype(code)*>(bytes);
    for (std::size_t i = begin; i < end; ++i) out[i] = table[codes[i]];
  };
  auto rows = [&](long long r0, long long r1, int) {
    const std::size_t begin = static_cast<std::size_t>(r0) * row;
    const std::size_t end = static_cast<std::size_t>(r1) * row;
    switch (type_) {
      case VoxelType::kUint8:
        convert(std::uint8_t{}, begin, end);
        break;
      case VoxelType::kUint16:
        convert(std::uint16_t{}, begin, end);
        break;
      case VoxelType::kInt16:
        convert(std::int16_t{}, begin, end);
        break;
    }
  };
  if (pool == nullptr) {
    rows(0, dims[1], 0);
  } else if (balance == nullptr) {
    pool->parallel_for(dims[1], rows);
  } else {
    pool->parallel_for(dims[1], *balance, rows);
  }
}

float RenderVolume::at(int x, int y, int z) const {
  const std::size_t i = static_cast<std::size_t>(y) * dims[0] + x;
  const std::uint8_t* bytes = slice_bytes(z);
  int code = 0;
  switch (type_) {
    case VoxelType::kUint8:
      code = bytes[i];
      break;
    case VoxelType::kUint16:
      code = reinterpret_cast<const std::uint16_t*>(bytes)[i];
      break;
    case VoxelType::kInt16:
      code = reinterpret_cast<const std::int16_t*>(bytes)[i];
      break;
  }
  return table_[static_cast<std::size_t>(code - code_min(type_))];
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

// Central-difference gradients of a slice, in physical units per render axis, from its
// intensities and its neighbours' (`before` and `after`: slices z-1 and z+1, or the slice itself
// at a border, `dz` voxels apart); gradient_samples() computes them where a sample needs them.
GradientSlices gradient_slices(const float* before, const float* here, const float* after, int nx,
                               int ny, int dz, const std::array<double, 3>& spacing) {
  GradientSlices s;
  s.before = before, s.here = here, s.after = after, s.nx = nx, s.ny = ny;
  for (int steps = 1; steps <= 2; ++steps) {
    s.scale_x[steps] = static_cast<float>(1.0 / (steps * spacing[0]));
    s.scale_y[steps] = static_cast<float>(1.0 / (steps * spacing[1]));
  }
  s.scale_z = static_cast<float>(1.0 / (dz * spacing[2]));
  return s;
}

class SliceRenderer {
 public:
  SliceRenderer(const RenderVolume& v, const RenderPlan& plan, const Camera& camera,
                const TransferFunction& tf, const RenderOptions& options, ThreadPool& pool)
      : v_(v),
        plan_(plan),
        tf_(tf),
        options_(options),
        pool_(pool),
        sample_balance_(pool.size()),
        convert_balance_(pool.size()) {
    light_ = normalized(plan.frame.direction_to_render(-1.0 * camera.forward));
    per_thread_samples_.resize(pool.size());
    per_thread_across_.resize(pool.size());
    per_thread_values_.resize(pool.size());
    per_thread_visible_.resize(pool.size());
    per_thread_batch_.resize(pool.size());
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
    const float* slice = intensities(z);
    const int z0 = std::max(z - 1, 0), z1 = std::min(z + 1, v_.dims[2] - 1);
    const GradientSlices gradient =
        gradient_slices(phong ? intensities(z0) : slice, slice, phong ? intensities(z1) : slice, nx,
                        ny, z1 - z0, plan_.spacing);
    const std::size_t stride = static_cast<std::size_t>(nx);
    const PhongParams& ph = options_.phong;
    ShadeParams shade;
    shade.phong = phong;
    shade.ambient = ph.ambient, shade.diffuse = ph.diffuse, shade.specular = ph.specular;
    shade.shininess = ph.shininess, shade.gradient_fade = ph.gradient_fade;
    shade.lx = static_cast<float>(light_.x), shade.ly = static_cast<float>(light_.y);
    shade.lz = static_cast<float>(light_.z);
    const bool f2b = inherited != nullptr;
    const float stop = options_.termination_opacity;
    std::fill(per_thread_samples_.begin(), per_thread_samples_.end(), 0);
    const std::size_t columns = tx.index.size();

    const TransferFunction::LiveRanges& live = tf_.live_ranges();
    static_assert(sizeof(Rgba) == 4 * sizeof(float), "the colour table is read as floats");
    const float* colour_table = &tf_.table().front().r;
    constexpr float kScale = TransferFunction::kTableSize - 1;

    pool_.parallel_for(
        s.rows(), sample_balance_, [&](long long row_begin, long long row_end, int worker) {
          long long taken = 0;
          std::vector<float>& value = per_thread_values_[worker];
          std::vector<int>& visible = per_thread_visible_[worker];
          ShadeBatch& batch = per_thread_batch_[worker];
          // The first half of every bilinear sample: each voxel row this chunk's rays fall between,
          // interpolated along x at every ray column (the ray rows between the same two voxel rows
          // share it). Rows of it: first_row .. last_row.
          std::vector<float>& across = per_thread_across_[worker];
          const int first_row = ty.index[row_begin], last_row = ty.index[row_end - 1] + 1;
          across.resize(static_cast<std::size_t>(last_row - first_row + 1) * columns);
          for (int r = first_row; r <= last_row; ++r) {
            interpolate_row(slice + static_cast<std::size_t>(r) * stride, tx.index.data(),
                            tx.frac.data(),
                            &across[static_cast<std::size_t>(r - first_row) * columns], columns);
          }
          value.resize(columns);
          visible.resize(columns);
          for (long long row = row_begin; row < row_end; ++row) {
            const int ky = s.ky_lo + static_cast<int>(row);
            const float fy = ty.frac[row];
            const float* top =
                &across[static_cast<std::size_t>(ty.index[row] - first_row) * columns];
            const float* bottom = top + columns;
            Rgba* out = &buffer.at_local(s.kx_lo - buffer.x.lo, ky - buffer.y.lo);
            const Rgba* front =
                f2b ? &inherited->at_local(s.kx_lo - buffer.x.lo, ky - buffer.y.lo) : nullptr;
            // Every sample's value, and which can be other than transparent (most samples of a
            // scene are not); those are classified, shaded and composited, as a transparent
            // sample composites to exactly what was there.
            const std::size_t opaque =
                sample_row(top, bottom, fy, kScale, live.lo.data(), live.hi.data(), live.count,
                           value.data(), visible.data(), columns);
            // The samples to composite, then their colour, gradient and shading as a batch.
            std::size_t count = opaque;
            if (f2b) {
              // Front to back a ray past the termination opacity takes no sample.
              std::size_t next = 0;
              count = 0;
              for (std::size_t c = 0; c < columns; ++c) {
                const bool live = next < opaque && static_cast<std::size_t>(visible[next]) == c;
                next += live;
                if (front[c].a + (1 - front[c].a) * out[c].a >= stop) continue;
                ++taken;
                if (live) visible[count++] = static_cast<int>(c);
              }
            } else {
              taken += static_cast<long long>(columns);
            }
            batch.resize(count);
            lookup_colours(colour_table, TransferFunction::kTableSize, value.data(), visible.data(),
                           count, batch.r.data(), batch.g.data(), batch.b.data(), batch.a.data());
            if (phong) {
              gradient_samples(gradient, ty.index[row], fy, tx.index.data(), tx.frac.data(),
                               visible.data(), count, batch.gx.data(), batch.gy.data(),
                               batch.gz.data());
            }
            shade_samples(shade, batch.gx.data(), batch.gy.data(), batch.gz.data(), batch.r.data(),
                          batch.g.data(), batch.b.data(), batch.a.data(), count);
            for (std::size_t k = 0; k < count; ++k) {
              const float a = batch.a[k], cr = batch.r[k], cg = batch.g[k], cb = batch.b[k];
              Rgba& acc = out[visible[k]];
              if (!f2b) {
                const float t1 = 1 - a;
                acc = {cr + t1 * acc.r, cg + t1 * acc.g, cb + t1 * acc.b, a + t1 * acc.a};
              } else {
                const float t1 = 1 - acc.a;
                acc.r += t1 * cr, acc.g += t1 * cg, acc.b += t1 * cb, acc.a += t1 * a;
              }
            }
          }
          per_thread_samples_[worker] += taken;
        });
    for (long long n : per_thread_samples_) stat.samples += n;
    return stat;
  }

 private:
  // Slice z's intensities, converted once: the renderer walks the slices in order and the
  // gradient stencil needs z-1, z and z+1, so three are kept.
  const float* intensities(int z) {
    for (Cached& c : cache_) {
      if (c.z == z) return c.values.data();
    }
    Cached* victim = &cache_[0];
    for (Cached& c : cache_) {
      if (c.z < 0) {
        victim = &c;
        break;
      }
      if (std::abs(c.z - z) > std::abs(victim->z - z)) victim = &c;
    }
    const int nx = v_.dims[0], ny = v_.dims[1];
    victim->values.resize(static_cast<std::size_t>(nx) * ny);
    victim->z = z;
    v_.slice(z, victim->values.data(), &pool_, &convert_balance_);
    return victim->values.data();
  }

  struct Cached {
    int z = -1;
    std::vector<float> values;
  };
  std::array<Cached, 3> cache_;
  const RenderVolume& v_;
  const RenderPlan& plan_;
  const TransferFunction& tf_;
  const RenderOptions& options_;
  ThreadPool& pool_;
  // Each thread keeps to its own rows of the ray buffer and of the slices, slice after slice.
  ThreadPool::Balance sample_balance_, convert_balance_;
  Vec3 light_;
  std::vector<long long> per_thread_samples_;
  std::vector<std::vector<float>> per_thread_across_, per_thread_values_;
  std::vector<std::vector<int>> per_thread_visible_;
  // One row's samples to composite, as arrays for the shading kernel.
  struct ShadeBatch {
    std::vector<float> gx, gy, gz, r, g, b, a;
    void resize(std::size_t n) {
      for (auto* v : {&gx, &gy, &gz, &r, &g, &b, &a}) {
        if (v->size() < n) v->resize(n);
      }
    }
  };
  std::vector<ShadeBatch> per_thread_batch_;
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
      buffer = i == count - 1 ? RayBuffer(r.x, r.y)
                              : bartlett_merge(buffer, plan.regions[i + 1], r, &pool);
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
    in_front = i == 0 ? RayBuffer(r.x, r.y) : bilinear_split(in_front, r, &pool);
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
    const RayBuffer behind = bartlett_merge(own[i], plan.regions[i], plan.regions[i - 1], &pool);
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
