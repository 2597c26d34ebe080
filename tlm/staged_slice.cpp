#include "tlm/staged_slice.h"

// <tlm.h> first: the quantum keeper needs SystemC declared.
#include <tlm.h>
#include <tlm_utils/tlm_quantumkeeper.h>

namespace erp::tlm_model {

long long composite_slice(const hw::FrameRegisters& regs, const hw::ShaderTables& tables,
                          const hw::VoxelMemory& volume, const hw::SliceWork& work,
                          hw::FrameEngine& engine, int pes, StageRunner& runner,
                          tlm_utils::tlm_quantumkeeper& qk) {
  const hw::Formats& f = regs.formats;
  const hw::RegionRegisters& region = engine.region();
  const int nx = volume.dims[0], ny = volume.dims[1];
  hw::Rgba16* buffer = engine.buffer();
  const std::uint32_t* in_front = engine.in_front();
  const bool f2b = in_front != nullptr;

  // Each lane keeps, per beat, the ray it belongs to and where its footprint starts.
  struct Ray {
    std::size_t ray, at;
    std::int32_t wx, wy;
  };
  std::vector<std::vector<Ray>> rays(pes);
  std::vector<SamplerBurst> sampling(pes);
  for (int ky = work.y_first; ky <= work.y_last; ++ky) {
    const hw::AxisTap ty = hw::axis_tap(work.y[ky].weighted, ny, f);
    for (int kx = work.x_first; kx <= work.x_last; ++kx) {
      const std::size_t ray = static_cast<std::size_t>(ky) * region.x.count + kx;
      if (f2b && hw::opacity_through(in_front[ray], buffer[ray].a, f) >= regs.termination_opacity) {
        continue;
      }
      const hw::AxisTap tx = hw::axis_tap(work.x[kx].weighted, nx, f);
      const int pe = owning_pe(work.x[kx], nx, pes, f.weight_bits);
      rays[pe].push_back(
          {ray, static_cast<std::size_t>(ty.index) * nx + tx.index, tx.weight, ty.weight});
      sampling[pe].requests.push_back({work.x[kx].weighted, work.y[ky].weighted});
    }
  }
  long long taken = 0;
  for (auto& lane : sampling) {
    lane.slice = volume.slice(work.z);
    lane.nx = nx;
    lane.ny = ny;
    taken += static_cast<long long>(lane.requests.size());
  }
  runner.run(Stage::kSampler, sampling, qk);

  // Transparent samples add nothing; the rest are shaded with their interpolated gradient.
  std::vector<ShaderBurst> shading(pes);
  for (int pe = 0; pe < pes; ++pe) {
    std::vector<Ray> kept;
    for (std::size_t i = 0; i < rays[pe].size(); ++i) {
      const std::uint16_t sample = sampling[pe].samples[i];
      if (tables.rgba[sample][3] == 0) continue;
      const Ray& r = rays[pe][i];
      hw::ShaderRequest q;
      q.sample = sample;
      if (regs.shader.phong) {
        const std::vector<std::int32_t>* g[3] = {&work.gx, &work.gy, &work.gz};
        for (int c = 0; c < 3; ++c) {
          const std::int32_t* s = g[c]->data();
          q.gradient[c] = hw::sample_gradient(s[r.at], s[r.at + 1], s[r.at + nx], s[r.at + nx + 1],
                                              r.wx, r.wy, f);
        }
      }
      shading[pe].requests.push_back(q);
      kept.push_back(r);
    }
    rays[pe] = std::move(kept);
  }
  runner.run(Stage::kShader, shading, qk);

  // Back to front the sample goes over the ray; front to back the ray goes over the sample:
  // the same "over" with its operands swapped.
  std::vector<CompositorBurst> compositing(pes);
  for (int pe = 0; pe < pes; ++pe) {
    for (std::size_t i = 0; i < rays[pe].size(); ++i) {
      const hw::Rgba16& colour = shading[pe].colours[i];
      const hw::Rgba16& partial = buffer[rays[pe][i].ray];
      compositing[pe].beats.push_back(f2b ? hw::CompositorBeat{partial, colour}
                                          : hw::CompositorBeat{colour, partial});
    }
  }
  runner.run(Stage::kCompositor, compositing, qk);
  for (int pe = 0; pe < pes; ++pe) {
    for (std::size_t i = 0; i < rays[pe].size(); ++i) {
      buffer[rays[pe][i].ray] = compositing[pe].rays[i];
    }
  }
  return taken;
}

}  // namespace erp::tlm_model
