#include "host/golden_frame.h"

#include <chrono>

#include "host/registers.h"
#include "reference/warp.h"

namespace erp::host {

std::uint64_t fnv1a(const void* data, std::size_t bytes, std::uint64_t hash) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) hash = (hash ^ p[i]) * 1099511628211ull;
  return hash;
}

namespace {

using hw::Rgba16;

struct RegionBuffer {
  std::vector<Rgba16> rays;
  std::vector<std::uint32_t> opacity;  // front to back: opacity in front of the region
};

class GoldenRenderer {
 public:
  GoldenRenderer(const hw::FrameRegisters& regs, const hw::ShaderTables& tables,
                 const hw::VoxelMemory& volume, ThreadPool& pool)
      : regs_(regs), tables_(tables), volume_(volume), pool_(pool) {}

  // Every slice of one region in processing order, into `buffer`.
  void render_region(int index, RegionBuffer& buffer, std::vector<SliceStat>& stats,
                     long long& samples) {
    const hw::RegionRegisters& r = regs_.regions[index];
    hw::AxisStepper sx(r.step_x), sy(r.step_y);
    const bool f2b = regs_.front_to_back;
    const int count = r.slice_last - r.slice_first + 1;
    for (int n = 0; n < count; ++n) {
      const int z = f2b ? r.slice_first + n : r.slice_last - n;
      if (n > 0) sx.next_slice(r.step_x), sy.next_slice(r.step_y);
      hw::prepare_slice(r, sx, sy, regs_.formats, z, work_);
      SliceStat stat{z, index, work_.columns(), work_.rows(), 0};
      if (work_.rows() > 0 && work_.columns() > 0) {
        if (regs_.shader.phong) {
          const std::size_t n = static_cast<std::size_t>(volume_.dims[0]) * volume_.dims[1];
          work_.gx.resize(n), work_.gy.resize(n), work_.gz.resize(n);
          pool_.parallel_for(volume_.dims[1], [&](long long b, long long e, int) {
            hw::gradient_rows(volume_, z, static_cast<int>(b), static_cast<int>(e), work_);
          });
        }
        std::vector<long long> taken(pool_.size(), 0);
        pool_.parallel_for(work_.rows(), [&](long long b, long long e, int worker) {
          taken[worker] += hw::composite_rows(
              regs_, tables_, r, volume_, work_, static_cast<int>(b), static_cast<int>(e),
              buffer.rays.data(), f2b ? buffer.opacity.data() : nullptr);
        });
        for (long long t : taken) stat.samples += t;
      }
      samples += stat.samples;
      stats.push_back(stat);
    }
  }

 private:
  const hw::FrameRegisters& regs_;
  const hw::ShaderTables& tables_;
  const hw::VoxelMemory& volume_;
  ThreadPool& pool_;
  hw::SliceWork work_;
};

std::size_t window_size(const hw::RegionRegisters& r) {
  return static_cast<std::size_t>(r.x.count) * r.y.count;
}

}  // namespace

GoldenFrame render_golden_frame(const Scene& scene, const RenderOptions& options,
                                const hw::Formats& formats, ThreadPool& pool) {
  GoldenFrame g;
  Frame& f = g.frame;
  const FrameSetup setup = prepare_frame(scene, options, pool);
  f.camera = setup.camera;
  auto t = std::chrono::steady_clock::now();
  const hw::FrameRegisters regs = make_registers(setup.plan, setup.camera, options, formats);
  const auto tables = make_tables(setup.tf, options.phong, formats);
  const hw::VoxelMemory volume = quantise_volume(setup.volume, formats);
  f.times.prepare_s = setup.prepare_s + seconds_since(t);

  t = std::chrono::steady_clock::now();
  GoldenRenderer renderer(regs, *tables, volume, pool);
  const int count = static_cast<int>(regs.regions.size());
  RenderResult& result = f.result;
  result.plan = setup.plan;
  RegionBuffer buffer;
  if (!regs.front_to_back) {
    for (int i = count - 1; i >= 0; --i) {
      const hw::RegionRegisters& r = regs.regions[i];
      std::vector<Rgba16> next(window_size(r));
      if (i < count - 1) {
        const hw::RegionRegisters& back = regs.regions[i + 1];
        hw::bartlett_merge(buffer.rays.data(), back.x, back.y, back.shift_x, back.shift_y,
                           next.data(), r.x, r.y, formats);
      }
      buffer.rays = std::move(next);
      renderer.render_region(i, buffer, result.slices, result.samples);
    }
  } else {
    // As the reference: each region's own part, the opacity in front split to the next region
    // for early termination, then the parts combined from the back.
    std::vector<std::vector<Rgba16>> own(count);
    std::vector<Rgba16> in_front;
    for (int i = 0; i < count; ++i) {
      const hw::RegionRegisters& r = regs.regions[i];
      std::vector<Rgba16> split(window_size(r));
      if (i > 0) {
        const hw::RegionRegisters& front = regs.regions[i - 1];
        hw::bilinear_split(in_front.data(), front.x, front.y, r.shift_x, r.shift_y, split.data(),
                           r.x, r.y, formats);
      }
      buffer.rays.assign(window_size(r), Rgba16{});
      buffer.opacity.resize(window_size(r));
      for (std::size_t k = 0; k < split.size(); ++k) buffer.opacity[k] = split[k].a;
      renderer.render_region(i, buffer, result.slices, result.samples);
      in_front.assign(window_size(r), Rgba16{});
      for (std::size_t k = 0; k < split.size(); ++k) {
        in_front[k].a = hw::opacity_through(buffer.opacity[k], buffer.rays[k].a, formats);
      }
      own[i] = std::move(buffer.rays);
    }
    for (int i = count - 1; i >= 1; --i) {
      const hw::RegionRegisters &back = regs.regions[i], &front = regs.regions[i - 1];
      std::vector<Rgba16> behind(window_size(front));
      hw::bartlett_merge(own[i].data(), back.x, back.y, back.shift_x, back.shift_y, behind.data(),
                         front.x, front.y, formats);
      for (std::size_t k = 0; k < behind.size(); ++k) {
        own[i - 1][k] = hw::composite_b2f(behind[k], own[i - 1][k], formats);
      }
    }
    buffer.rays = std::move(own[0]);
  }
  f.times.render_s = seconds_since(t);

  g.baseplane_words = std::move(buffer.rays);
  g.baseplane_hash = fnv1a(g.baseplane_words.data(), g.baseplane_words.size() * sizeof(Rgba16));
  const Region& front = setup.plan.regions[0];
  result.baseplane = RayBuffer(front.x, front.y);
  const float scale = 1.0f / static_cast<float>(std::int64_t{1} << formats.accum_bits);
  for (std::size_t k = 0; k < g.baseplane_words.size(); ++k) {
    const Rgba16& w = g.baseplane_words[k];
    result.baseplane.rays[k] = {w.r * scale, w.g * scale, w.b * scale, w.a * scale};
  }
  t = std::chrono::steady_clock::now();
  f.image = warp_to_image(result.baseplane, result.plan, f.camera, pool);
  f.times.warp_s = seconds_since(t);
  const auto rgb = to_rgb8(f.image);
  g.image_hash = fnv1a(rgb.data(), rgb.size());
  return g;
}

}  // namespace erp::host
