#include "tlm/stage_kernels.h"

// <tlm.h> first: the quantum keeper needs SystemC declared.
#include <tlm.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include <algorithm>

namespace erp::tlm_model {
namespace {

constexpr const char* kStageNames[kStageCount] = {"stepper", "sampler", "shader", "compositor",
                                                  "resampler"};

long long beats_cycles(const hw::PipelineParams& k, std::size_t beats, double latency) {
  if (beats == 0) return 0;  // an idle lane takes no time
  return static_cast<long long>(beats) * static_cast<long long>(k.pe_initiation_interval) +
         static_cast<long long>(latency);
}

// One beat out per beat in through a Vitis top `top(in, out, count)`.
template <typename In, typename Out, typename Top>
void stream_through(const std::vector<In>& beats, std::vector<Out>& results, Top top) {
  hls::stream<In> in("in");
  hls::stream<Out> out("out");
  for (const In& b : beats) in.write(b);
  top(in, out, static_cast<int>(beats.size()));
  results.resize(beats.size());
  for (Out& r : results) r = out.read();
}

}  // namespace

const char* stage_name(Stage stage) { return kStageNames[static_cast<int>(stage)]; }

bool parse_stage(const std::string& name, Stage& stage) {
  for (int s = 0; s < kStageCount; ++s) {
    if (name == kStageNames[s]) {
      stage = static_cast<Stage>(s);
      return true;
    }
  }
  return false;
}

long long estimate_cycles(const hw::PipelineParams& k, const StepperBurst& b) {
  return beats_cycles(k, static_cast<std::size_t>(b.regs.rays) * b.slices, k.stepper_latency);
}
long long estimate_cycles(const hw::PipelineParams& k, const SamplerBurst& b) {
  if (b.requests.empty()) return 0;  // an idle lane does not load the slice
  return static_cast<long long>(b.nx) * b.ny +
         beats_cycles(k, b.requests.size(), k.sampler_latency);
}
long long estimate_cycles(const hw::PipelineParams& k, const ShaderBurst& b) {
  return beats_cycles(k, b.requests.size(), k.shader_latency);
}
long long estimate_cycles(const hw::PipelineParams& k, const CompositorBurst& b) {
  return beats_cycles(k, b.beats.size(), k.compositor_latency);
}
long long estimate_cycles(const hw::PipelineParams& k, const ResamplerBurst& b) {
  return beats_cycles(k, b.windows.size(), k.resampler_latency);
}
long long estimate_table_cycles(const hw::Formats& f) {
  return (1ll << f.voxel_bits) + (1ll << f.normal_bits);
}

GoldenKernels::GoldenKernels(const hw::PipelineParams& params, const hw::Formats& formats,
                             double clock_period_ns)
    : params_(params), formats_(formats), period_ns_(clock_period_ns) {}

long long GoldenKernels::spend(long long cycles, tlm_utils::tlm_quantumkeeper& qk) const {
  qk.inc(sc_core::sc_time(static_cast<double>(cycles) * period_ns_, sc_core::SC_NS));
  return cycles;
}

template <typename Burst>
long long GoldenKernels::charge(const std::vector<Burst>& lanes,
                                tlm_utils::tlm_quantumkeeper& qk) const {
  long long longest = 0;
  for (const Burst& b : lanes) longest = std::max(longest, estimate_cycles(params_, b));
  return spend(longest, qk);
}

long long GoldenKernels::load_tables(const hw::ShaderTables& tables,
                                     const hw::ShaderRegisters& regs,
                                     tlm_utils::tlm_quantumkeeper& qk) {
  hw::load_shader_tables(tables);
  shader_ = regs;
  return spend(estimate_table_cycles(formats_), qk);
}

long long GoldenKernels::run(std::vector<StepperBurst>& lanes, tlm_utils::tlm_quantumkeeper& qk) {
  for (StepperBurst& b : lanes) {
    hls::stream<hw::AxisPosition> out("positions");
    hw::ray_stepper(b.regs.first_position, b.regs.first_spacing, b.regs.position_step,
                    b.regs.spacing_step, b.regs.rays, b.regs.voxels, b.slices, out);
    b.positions.resize(static_cast<std::size_t>(b.regs.rays) * b.slices);
    for (auto& p : b.positions) p = out.read();
  }
  return charge(lanes, qk);
}

long long GoldenKernels::run(std::vector<SamplerBurst>& lanes, tlm_utils::tlm_quantumkeeper& qk) {
  for (SamplerBurst& b : lanes) {
    if (b.requests.empty()) continue;
    hls::stream<std::uint16_t> voxels("voxels");
    for (std::size_t i = 0; i < static_cast<std::size_t>(b.nx) * b.ny; ++i) {
      voxels.write(b.slice[i]);
    }
    stream_through(b.requests, b.samples, [&](auto& in, auto& out, int n) {
      hw::sampler(voxels, b.nx, b.ny, in, out, n);
    });
  }
  return charge(lanes, qk);
}

long long GoldenKernels::run(std::vector<ShaderBurst>& lanes, tlm_utils::tlm_quantumkeeper& qk) {
  for (ShaderBurst& b : lanes) {
    stream_through(b.requests, b.colours,
                   [&](auto& in, auto& out, int n) { hw::shade_through_top(shader_, in, out, n); });
  }
  return charge(lanes, qk);
}

long long GoldenKernels::run(std::vector<CompositorBurst>& lanes,
                             tlm_utils::tlm_quantumkeeper& qk) {
  // The free-running tops take one beat a call.
  for (CompositorBurst& b : lanes) {
    stream_through(b.beats, b.rays, [](auto& in, auto& out, int n) {
      for (int i = 0; i < n; ++i) hw::compositor(in, out);
    });
  }
  return charge(lanes, qk);
}

long long GoldenKernels::run(std::vector<ResamplerBurst>& lanes, tlm_utils::tlm_quantumkeeper& qk) {
  for (ResamplerBurst& b : lanes) {
    stream_through(b.windows, b.rays, [](auto& in, auto& out, int n) {
      for (int i = 0; i < n; ++i) hw::resampler(in, out);
    });
  }
  return charge(lanes, qk);
}

}  // namespace erp::tlm_model
