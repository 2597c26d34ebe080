#include "host/golden_frame.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "hls/golden/engine.h"
#include "host/registers.h"
#include "reference/warp.h"

namespace erp::host {

std::uint64_t fnv1a(const void* data, std::size_t bytes, std::uint64_t hash) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) hash = (hash ^ p[i]) * 1099511628211ull;
  return hash;
}

namespace {

// The voxel rows each thread's gradient pass computes: from the first voxel row under the first
// ray row of its part of the composite (`ray_parts`), so that each thread computes the gradient
// rows it then samples (and the rows of the incoming slice it quantises) in its own cache.
std::vector<long long> voxel_parts(const std::vector<long long>& ray_parts,
                                   const hw::SliceWork& work, int ny, const hw::Formats& f) {
  std::vector<long long> parts(ray_parts.size(), ny);
  parts[0] = 0;
  for (std::size_t t = 1; t + 1 < ray_parts.size(); ++t) {
    long long row = ny;
    if (ray_parts[t] < work.rows()) {
      row = hw::axis_tap(work.y[work.y_first + ray_parts[t]].weighted, ny, f).index;
    }
    parts[t] = std::clamp<long long>(row, parts[t - 1], ny);
  }
  return parts;
}

// Every slice of one region in processing order: positions, gradients and rows across threads.
void render_region(hw::FrameEngine& engine, SliceRing& ring, int index, ThreadPool& pool,
                   hw::SliceWork& work, std::vector<SliceStat>& stats, long long& samples,
                   hw::StageRecord* record, ThreadPool::Balance& balance) {
  const hw::FrameRegisters& regs = engine.registers();
  const hw::RegionRegisters& r = regs.regions[index];
  hw::AxisStepper sx(r.step_x), sy(r.step_y);
  if (record) {
    record->steppers.push_back({r.step_x, engine.slice_count(index)});
    record->steppers.push_back({r.step_y, engine.slice_count(index)});
  }
  for (int n = 0; n < engine.slice_count(index); ++n) {
    const int z = engine.slice_at(index, n);
    if (n > 0) sx.next_slice(r.step_x), sy.next_slice(r.step_y);
    hw::prepare_slice(r, sx, sy, regs.formats, z, work);
    const hw::VoxelMemory& volume = ring.memory();
    const bool sampled = work.rows() > 0 && work.columns() > 0;
    // The neighbour the walk reaches next comes in row by row inside the gradient pass.
    const int next = regs.front_to_back ? z + 1 : z - 1;
    const bool incoming = regs.shader.phong && sampled && !record && next >= 0 &&
                          next < volume.dims[2] && !ring.holds(next);
    ring.hold_except(z, regs.shader.phong, incoming ? next : -1, record ? nullptr : &pool);
    SliceStat stat{z, index, work.columns(), work.rows(), 0};
    if (sampled) {
      if (regs.shader.phong) {
        const std::size_t n_voxels = static_cast<std::size_t>(volume.dims[0]) * volume.dims[1];
        work.gx.resize(n_voxels), work.gy.resize(n_voxels), work.gz.resize(n_voxels);
        const std::vector<long long> parts =
            voxel_parts(pool.parts(work.rows(), balance), work, volume.dims[1], regs.formats);
        auto gradient = [&](long long b, long long e, int) {
          if (incoming) ring.quantise_rows(next, static_cast<int>(b), static_cast<int>(e));
          hw::gradient_rows(volume, z, static_cast<int>(b), static_cast<int>(e), work);
        };
        if (record) {
          gradient(0, volume.dims[1], 0);
        } else {
          pool.parallel_for_parts(parts, gradient);
        }
        if (incoming) ring.mark_held(next);
      }
      if (record) {
        const std::size_t n_voxels = static_cast<std::size_t>(volume.dims[0]) * volume.dims[1];
        record->slices.push_back({volume.dims[0],
                                  volume.dims[1],
                                  {volume.slice(z), volume.slice(z) + n_voxels},
                                  {},
                                  {}});
        stat.samples = engine.composite(work, 0, static_cast<int>(work.rows()));
      } else {
        std::vector<long long> taken(pool.size(), 0);
        pool.parallel_for(work.rows(), balance, [&](long long b, long long e, int worker) {
          taken[worker] += engine.composite(work, static_cast<int>(b), static_cast<int>(e));
        });
        for (long long t : taken) stat.samples += t;
      }
    }
    samples += stat.samples;
    stats.push_back(stat);
  }
}

}  // namespace

hw::RayWindow render_baseplane(const hw::FrameRegisters& regs, const hw::ShaderTables& tables,
                               SliceRing& ring, ThreadPool& pool, RenderResult& result,
                               hw::StageRecord* record) {
  hw::FrameEngine engine(regs, tables, ring.memory());
  engine.set_record(record);
  engine.set_row_runner([&pool](int rows, const std::function<void(int, int)>& body) {
    pool.parallel_for(rows, [&](long long begin, long long end, int) {
      body(static_cast<int>(begin), static_cast<int>(end));
    });
  });
  hw::SliceWork work;
  // The ray rows, each thread keeping to its own slice after slice (and the voxel rows under
  // them).
  ThreadPool::Balance balance(pool.size());
  for (int step = 0; step < engine.regions(); ++step) {
    const int region = engine.region_at(step);
    engine.begin_region(region);
    render_region(engine, ring, region, pool, work, result.slices, result.samples, record, balance);
    engine.end_region();
  }
  return engine.finish();
}

GoldenFrame render_golden_frame(const Scene& scene, const RenderOptions& options,
                                const hw::Formats& formats, ThreadPool& pool,
                                hw::StageRecord* record) {
  GoldenFrame g;
  Frame& f = g.frame;
  const FrameSetup setup = prepare_frame(scene, options, pool);
  auto t = std::chrono::steady_clock::now();
  const hw::FrameRegisters regs = make_registers(setup.plan, setup.camera, options, formats);
  const auto tables = make_tables(setup.tf, options.phong, formats);
  SliceRing ring(setup.volume, formats);
  f.times.prepare_s = setup.prepare_s + seconds_since(t);

  t = std::chrono::steady_clock::now();
  RenderResult& result = f.result;
  g.baseplane_words = render_baseplane(regs, *tables, ring, pool, result, record);
  if (record) {
    g.registers = std::make_shared<hw::FrameRegisters>(regs);
    g.tables = std::make_shared<hw::ShaderTables>(*tables);
  }
  f.times.render_s = seconds_since(t);
  t = std::chrono::steady_clock::now();
  finish_golden_frame(g, setup, formats, pool, options.warp_filter);
  f.times.warp_s = seconds_since(t);
  return g;
}

void finish_golden_frame(GoldenFrame& g, const FrameSetup& setup, const hw::Formats& formats,
                         ThreadPool& pool, WarpFilter filter) {
  Frame& f = g.frame;
  RenderResult& result = f.result;
  result.plan = setup.plan;
  f.camera = setup.camera;
  const Region& front = setup.plan.regions[0];
  result.baseplane = RayBuffer(front.x, front.y);
  const float scale = 1.0f / static_cast<float>(std::int64_t{1} << formats.accum_bits);
  pool.parallel_for(
      static_cast<long long>(g.baseplane_words.size()), [&](long long begin, long long end, int) {
        for (long long k = begin; k < end; ++k) {
          const hw::Rgba16& w = g.baseplane_words[k];
          result.baseplane.rays[k] = {w.r * scale, w.g * scale, w.b * scale, w.a * scale};
        }
      });
  f.image = warp_to_image(result.baseplane, result.plan, f.camera, pool, filter);
}

std::uint64_t GoldenFrame::baseplane_hash() const {
  return fnv1a(baseplane_words.data(), baseplane_words.size() * sizeof(hw::Rgba16));
}

std::uint64_t GoldenFrame::image_hash() const {
  const auto rgb = to_rgb8(frame.image);
  return fnv1a(rgb.data(), rgb.size());
}

nlohmann::json content_hash_json(const GoldenFrame& g) {
  auto hex = [](std::uint64_t v) {
    char text[24];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
    return std::string(text);
  };
  return {{"baseplane_fnv1a64", hex(g.baseplane_hash())},
          {"image_rgb8_fnv1a64", hex(g.image_hash())}};
}

}  // namespace erp::host
