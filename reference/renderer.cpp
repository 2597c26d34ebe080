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

void RenderVolume::slice_rows(int z, int row_begin, int row_end, float* out) const {
  const std::size_t begin = static_cast<std::size_t>(row_begin) * dims[0];
  const std::size_t end = static_cast<std::size_t>(row_end) * dims[0];
  const float* table = table_.data() - code_min(type_);
  const std::uint8_t* bytes = slice_bytes(z);
  auto convert = [&](auto code) {
    const auto* codes = reinterpret_cast<const decltype(code)*>(bytes);
    for (std::size_t i = begin; i < end; ++i) out[i] = table[codes[i]];
  };
  switch (type_) {
    case VoxelType::kUint8:
      convert(std::uint8_t{});
      break;
    case VoxelType::kUint16:
      convert(std::uint16_t{});
      break;
    case VoxelType::kInt16:
      convert(std::int16_t{});
      break;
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

void axis_taps(double eye_c, const Lattice& lat, int lo, int hi, double scale, int n, AxisTaps& t) {
  t.index.resize(static_cast<std::size_t>(std::max(hi - lo + 1, 0)));
  t.frac.resize(t.index.size());
  for (int k = lo; k <= hi; ++k) {
    const double p = RenderPlan::ray_position(eye_c, lat.offset, k, scale);
    const int i = std::min(static_cast<int>(p), n - 2);  // p == n-1 interpolates with fraction 1
    t.index[k - lo] = i;
    t.frac[k - lo] = static_cast<float>(p - i);
  }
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

// Renders region by region. Within a region no ray reads another, so each thread takes one band
// of the region's window rows and carries it through several slices in order: a band's rays and
// converted voxel rows stay in that core's caches, and the threads meet once per pass of
// kSlicesPerPass slices, not at every slice. One band per thread, because the rows where two
// bands meet are read by both (bands of a sixteenth of the window cost an eighth more work);
// rows cost unevenly (the floor of a scene is at its bottom), so the band split is rebalanced
// after every pass from the time each band took.
class RegionRenderer {
 public:
  RegionRenderer(const RenderVolume& v, const RenderPlan& plan, const Camera& camera,
                 const TransferFunction& tf, const RenderOptions& options, ThreadPool& pool)
      : v_(v),
        plan_(plan),
        tf_(tf),
        options_(options),
        pool_(pool),
        balance_(pool.size()),
        workers_(pool.size()) {
    const Vec3 light = normalized(plan.frame.direction_to_render(-1.0 * camera.forward));
    const PhongParams& ph = options_.phong;
    shade_.phong = options_.shading == Shading::kPhong;
    shade_.ambient = ph.ambient, shade_.diffuse = ph.diffuse, shade_.specular = ph.specular;
    shade_.shininess = ph.shininess, shade_.gradient_fade = ph.gradient_fade;
    shade_.lx = static_cast<float>(light.x), shade_.ly = static_cast<float>(light.y);
    shade_.lz = static_cast<float>(light.z);
  }

  // Samples region `index`'s slices into `buffer` (its window), back to front or front to back
  // as `inherited` is absent or given, and appends their statistics in processing order. Back to
  // front composites each sample in front of the partial ray; front to back accumulates the
  // region's own part behind what the ray already holds, and skips rays whose opacity, with
  // what lies in front of the region (`inherited`), has reached the termination opacity.
  void sample_region(int index, RayBuffer& buffer, const RayBuffer* inherited,
                     std::vector<SliceStat>& stats) {
    const Region& r = plan_.regions[index];
    const bool f2b = inherited != nullptr;
    std::vector<Slice>& slices = slices_;
    std::size_t used = 0;
    for (int k = 0; k <= r.slice_last - r.slice_first; ++k) {
      const int z = f2b ? r.slice_first + k : r.slice_last - k;
      const SliceRays rays = plan_.slice_rays(z);
      stats.push_back({z, rays.region, rays.columns(), rays.rows(), 0});
      if (rays.samples() == 0) continue;
      if (used == slices.size()) slices.emplace_back();
      slices[used++].rays = rays;
    }
    slices.resize(used);
    const std::size_t first_stat =
        stats.size() - static_cast<std::size_t>(r.slice_last - r.slice_first + 1);
    const int nx = v_.dims[0], ny = v_.dims[1];
    pool_.parallel_for(static_cast<long long>(slices.size()), [&](long long b, long long e, int) {
      for (long long k = b; k < e; ++k) {
        Slice& slice = slices[static_cast<std::size_t>(k)];
        const SliceRays& s = slice.rays;
        axis_taps(plan_.eye.x, r.x, s.kx_lo, s.kx_hi, s.scale, nx, slice.tx);
        axis_taps(plan_.eye.y, r.y, s.ky_lo, s.ky_hi, s.scale, ny, slice.ty);
      }
    });
    for (Worker& w : workers_) w.samples.assign(slices.size(), 0);
    for (std::size_t pass = 0; pass < slices.size(); pass += kSlicesPerPass) {
      const std::size_t pass_end = std::min(slices.size(), pass + kSlicesPerPass);
      pool_.parallel_for(
          buffer.ny(), balance_, [&](long long band_begin, long long band_end, int worker) {
            for (std::size_t k = pass; k < pass_end; ++k) {
              const SliceRays& s = slices[k].rays;
              // This band's rows of the slice, counted from its first in-volume row.
              const long long row_begin =
                  std::max<long long>(band_begin + buffer.y.lo - s.ky_lo, 0);
              const long long row_end =
                  std::min<long long>(band_end + buffer.y.lo - s.ky_lo, s.rows());
              if (row_begin >= row_end) continue;
              workers_[worker].samples[k] +=
                  sample_rows(slices[k], row_begin, row_end, workers_[worker], buffer, inherited);
            }
          });
    }
    for (std::size_t k = 0, next = first_stat; k < slices.size(); ++k) {
      while (stats[next].z != slices[k].rays.z) ++next;
      for (const Worker& w : workers_) stats[next].samples += w.samples[k];
    }
  }

  // How the threads split a ray buffer's rows, for the passes over whole buffers between
  // regions.
  const ThreadPool::Balance& split() const { return balance_; }

 private:
  // One slice of a region: its in-volume rays and, per ray column and row, the lower voxel and
  // the bilinear fraction.
  struct Slice {
    SliceRays rays;
    AxisTaps tx, ty;
  };

  // One thread's converted slices. Each thread converts the voxel rows its own rays read: a
  // slice converted by one core and read by the other crosses between the cores' caches at every
  // slice, which costs more than converting the few rows where two bands meet twice. A band
  // walks its slices in order and the gradient stencil reads z-1, z and z+1, so a plane holds
  // one slice's rows [lo, hi), grown as later calls need more of them.
  class RowCache {
   public:
    // Slice z's plane (nx * ny floats, x fastest) with at least rows [lo, hi) in it, for the
    // sample of slice `centre`: a new slice replaces the one farthest from it, never one of the
    // three the stencil reads.
    const float* get(const RenderVolume& v, int z, int lo, int hi, int centre) {
      Plane* plane = nullptr;
      for (Plane& p : planes_) {
        if (p.z == z) plane = &p;
      }
      if (plane == nullptr) {
        plane = &planes_[0];
        for (Plane& p : planes_) {
          if (std::abs(p.z - centre) > std::abs(plane->z - centre)) plane = &p;
        }
        plane->values.resize(static_cast<std::size_t>(v.dims[0]) * v.dims[1]);
        plane->z = z, plane->lo = plane->hi = lo;
      }
      if (hi < plane->lo || lo > plane->hi) plane->lo = plane->hi = lo;  // another band's rows
      if (lo < plane->lo) {
        v.slice_rows(z, lo, plane->lo, plane->values.data());
        plane->lo = lo;
      }
      if (hi > plane->hi) {
        v.slice_rows(z, plane->hi, hi, plane->values.data());
        plane->hi = hi;
      }
      return plane->values.data();
    }

   private:
    static constexpr int kEmpty = -1000000;  // farther from any slice than every real one
    struct Plane {
      int z = kEmpty, lo = 0, hi = 0;
      std::vector<float> values;
    };
    std::array<Plane, 3> planes_;
  };

  // What one thread keeps between bands.
  struct Worker {
    RowCache rows;
    std::vector<long long> samples;  // taken per slice of the region
    // The first half of every bilinear sample of a band (rows of it: the band's voxel rows),
    // and one row's values, visible columns and samples to composite.
    std::vector<float> across, value;
    std::vector<int> visible;
    struct ShadeBatch {
      std::vector<float> gx, gy, gz, r, g, b, a;
      void resize(std::size_t n) {
        for (auto* v : {&gx, &gy, &gz, &r, &g, &b, &a}) {
          if (v->size() < n) v->resize(n);
        }
      }
    } batch;
  };

  // Rows [row_begin, row_end) of a slice, counted from its first in-volume row; returns the
  // samples taken.
  long long sample_rows(const Slice& slice, long long row_begin, long long row_end, Worker& w,
                        RayBuffer& buffer, const RayBuffer* inherited) {
    const SliceRays& s = slice.rays;
    const AxisTaps &tx = slice.tx, &ty = slice.ty;
    const int z = s.z, nx = v_.dims[0], ny = v_.dims[1];
    const int z0 = std::max(z - 1, 0), z1 = std::min(z + 1, v_.dims[2] - 1);
    const bool phong = shade_.phong, f2b = inherited != nullptr;
    const float stop = options_.termination_opacity;
    const std::size_t columns = tx.index.size(), stride = static_cast<std::size_t>(nx);
    const TransferFunction::LiveRanges& live = tf_.live_ranges();
    static_assert(sizeof(Rgba) == 4 * sizeof(float), "the colour table is read as floats");
    const float* colour_table = &tf_.table().front().r;
    constexpr float kScale = TransferFunction::kTableSize - 1;

    // The voxel rows these rays read: first_row .. last_row, and for the gradient the rows
    // either side of them in slice z and the same rows in its neighbours.
    const int first_row = ty.index[row_begin], last_row = ty.index[row_end - 1] + 1;
    const int end_row = last_row + 1;
    const float* voxels =
        phong ? w.rows.get(v_, z, std::max(first_row - 1, 0), std::min(end_row + 1, ny), z)
              : w.rows.get(v_, z, first_row, end_row, z);
    const GradientSlices gradient =
        phong ? gradient_slices(w.rows.get(v_, z0, first_row, end_row, z), voxels,
                                w.rows.get(v_, z1, first_row, end_row, z), nx, ny, z1 - z0,
                                plan_.spacing)
              : GradientSlices{};
    // Each voxel row these rays fall between, interpolated along x at every ray column (the ray
    // rows between the same two voxel rows share it).
    w.across.resize(static_cast<std::size_t>(last_row - first_row + 1) * columns);
    for (int row = first_row; row <= last_row; ++row) {
      interpolate_row(voxels + static_cast<std::size_t>(row) * stride, tx.index.data(),
                      tx.frac.data(),
                      &w.across[static_cast<std::size_t>(row - first_row) * columns], columns);
    }
    w.value.resize(columns);
    w.visible.resize(columns);
    long long taken = 0;
    for (long long row = row_begin; row < row_end; ++row) {
      const int ky = s.ky_lo + static_cast<int>(row);
      const float fy = ty.frac[row];
      const float* top = &w.across[static_cast<std::size_t>(ty.index[row] - first_row) * columns];
      const float* bottom = top + columns;
      Rgba* out = &buffer.at_local(s.kx_lo - buffer.x.lo, ky - buffer.y.lo);
      const Rgba* front =
          f2b ? &inherited->at_local(s.kx_lo - buffer.x.lo, ky - buffer.y.lo) : nullptr;
      int* visible = w.visible.data();
      // Every sample's value, and which can be other than transparent (most samples of a scene
      // are not); those are classified, shaded and composited, as a transparent sample
      // composites to exactly what was there.
      const std::size_t opaque = sample_row(top, bottom, fy, kScale, live.lo.data(), live.hi.data(),
                                            live.count, w.value.data(), visible, columns);
      // The samples to composite, then their colour, gradient and shading as a batch.
      std::size_t count = opaque;
      if (f2b) {
        // Front to back a ray past the termination opacity takes no sample.
        std::size_t next = 0;
        count = 0;
        for (std::size_t c = 0; c < columns; ++c) {
          const bool live_ray = next < opaque && static_cast<std::size_t>(visible[next]) == c;
          next += live_ray;
          if (front[c].a + (1 - front[c].a) * out[c].a >= stop) continue;
          ++taken;
          if (live_ray) visible[count++] = static_cast<int>(c);
        }
      } else {
        taken += static_cast<long long>(columns);
      }
      Worker::ShadeBatch& batch = w.batch;
      batch.resize(count);
      lookup_colours(colour_table, TransferFunction::kTableSize, w.value.data(), visible, count,
                     batch.r.data(), batch.g.data(), batch.b.data(), batch.a.data());
      if (phong) {
        gradient_samples(gradient, ty.index[row], fy, tx.index.data(), tx.frac.data(), visible,
                         count, batch.gx.data(), batch.gy.data(), batch.gz.data());
      }
      shade_samples(shade_, batch.gx.data(), batch.gy.data(), batch.gz.data(), batch.r.data(),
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
    return taken;
  }

  const RenderVolume& v_;
  const RenderPlan& plan_;
  const TransferFunction& tf_;
  const RenderOptions& options_;
  static constexpr std::size_t kSlicesPerPass = 4;
  ThreadPool& pool_;
  ThreadPool::Balance balance_;
  ShadeParams shade_;
  std::vector<Worker> workers_;
  std::vector<Slice> slices_;  // of the region being sampled, their taps' storage kept
};

// ray(k) for every ray k < n of a window, split over the pool as the renderer splits its rows:
// the passes over whole windows between regions.
template <typename Ray>
void for_rays(ThreadPool& pool, const ThreadPool::Balance& along, std::size_t n, Ray ray) {
  pool.parallel_for_along(static_cast<long long>(n), along, [&](long long b, long long e, int) {
    for (auto k = static_cast<std::size_t>(b); k < static_cast<std::size_t>(e); ++k) ray(k);
  });
}

}  // namespace

RenderResult render_reference(const RenderVolume& volume, const RenderPlan& plan,
                              const Camera& camera, const TransferFunction& tf,
                              const RenderOptions& options, ThreadPool& pool) {
  RenderResult result;
  result.plan = plan;
  RegionRenderer regions(volume, plan, camera, tf, options, pool);
  const int count = static_cast<int>(plan.regions.size());

  if (options.order == Order::kBackToFront) {
    // The windows shrink towards the eye, so two buffers taking turns (and the merge's scratch)
    // hold every region's window in the storage of the first.
    RayBuffer buffer, merged, scratch;
    for (int i = count - 1; i >= 0; --i) {
      const Region& r = plan.regions[i];
      if (i == count - 1) {
        buffer = RayBuffer(r.x, r.y, &pool);
      } else {
        bartlett_merge_into(buffer, plan.regions[i + 1], r, merged, scratch, &pool,
                            &regions.split());
        std::swap(buffer, merged);
      }
      regions.sample_region(i, buffer, nullptr, result.slices);
    }
    result.baseplane = std::move(buffer);
  } else {
    // Front to back: each region composites its own part of every ray; the opacity in front of
    // the region travels with the rays, split at each boundary, and only decides early
    // termination. The parts are then combined from the back, each region over the Bartlett
    // merge of the ones behind it, which is the back-to-front result whenever no ray stopped.
    std::vector<RayBuffer> own(count);
    RayBuffer in_front;
    for (int i = 0; i < count; ++i) {
      const Region& r = plan.regions[i];
      in_front = i == 0 ? RayBuffer(r.x, r.y, &pool) : bilinear_split(in_front, r, &pool);
      own[i] = RayBuffer(r.x, r.y, &pool);
      regions.sample_region(i, own[i], &in_front, result.slices);
      for_rays(pool, regions.split(), in_front.rays.size(), [&](std::size_t k) {
        float& o = in_front.rays[k].a;
        o += (1 - o) * own[i].rays[k].a;
      });
    }
    RayBuffer behind, scratch;
    for (int i = count - 1; i >= 1; --i) {
      bartlett_merge_into(own[i], plan.regions[i], plan.regions[i - 1], behind, scratch, &pool,
                          &regions.split());
      for_rays(pool, regions.split(), behind.rays.size(), [&](std::size_t k) {
        Rgba& a = own[i - 1].rays[k];
        const Rgba& b = behind.rays[k];
        const float t = 1 - a.a;
        a = {a.r + t * b.r, a.g + t * b.g, a.b + t * b.b, a.a + t * b.a};
      });
    }
    result.baseplane = std::move(own[0]);
  }
  for (const SliceStat& s : result.slices) result.samples += s.samples;
  return result;
}

}  // namespace erp
