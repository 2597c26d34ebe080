#include "tlm/stage_kernels.h"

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

GoldenKernels::GoldenKernels(const hw::PipelineParams& params, double clock_period_ns)
    : params_(params), period_ns_(clock_period_ns) {}

template <typename Burst>
long long GoldenKernels::charge(const std::vector<Burst>& lanes,
                                tlm_utils::tlm_quantumkeeper& qk) const {
  long long longest = 0;
  for (const Burst& b : lanes) longest = std::max(longest, estimate_cycles(params_, b));
  qk.inc(sc_core::sc_time(static_cast<double>(longest) * period_ns_, sc_core::SC_NS));
  return longest;
}

long long GoldenKernels::load_tables(const hw::ShaderTables& tables,
                                     const hw::ShaderRegisters& regs,
                                     tlm_utils::tlm_quantumkeeper& qk) {
  set_tables(tables, regs);
  const long long c = estimate_table_cycles(hw::kDefaultFormats);
  qk.inc(sc_core::sc_time(static_cast<double>(c) * period_ns_, sc_core::SC_NS));
  return c;
}

long long GoldenKernels::run(std::vector<StepperBurst>& lanes, tlm_utils::tlm_quantumkeeper& qk) {
  for (StepperBurst& b : lanes) {
    hls::stream<hw::AxisPosition> out("positions");
    hw::ray_stepper(b.regs, b.slices, out);
    b.positions.resize(static_cast<std::size_t>(b.regs.rays) * b.slices);
    for (auto& p : b.positions) p = out.read();
  }
  return charge(lanes, qk);
}

long long GoldenKernels::run(std::vector<SamplerBurst>& lanes, tlm_utils::tlm_quantumkeeper& qk) {
  for (SamplerBurst& b : lanes) {
    if (b.requests.empty()) continue;
    hls::stream<std::uint16_t> voxels("voxels"), samples("samples");
    hls::stream<hw::SamplerRequest> requests("requests");
    for (std::size_t i = 0; i < static_cast<std::size_t>(b.nx) * b.ny; ++i) {
      voxels.write(b.slice[i]);
    }
    for (const auto& q : b.requests) requests.write(q);
    hw::sampler(voxels, b.nx, b.ny, requests, samples, static_cast<int>(b.requests.size()));
    b.samples.resize(b.requests.size());
    for (auto& s : b.samples) s = samples.read();
  }
  return charge(lanes, qk);
}

long long GoldenKernels::run(std::vector<ShaderBurst>& lanes, tlm_utils::tlm_quantumkeeper& qk) {
  for (ShaderBurst& b : lanes) {
    hls::stream<hw::ShaderRequest> requests("requests");
    hls::stream<hw::Rgba16> colours("colours");
    for (const auto& q : b.requests) requests.write(q);
    hw::shader(*tables_, shader_, requests, colours, static_cast<int>(b.requests.size()));
    b.colours.resize(b.requests.size());
    for (auto& c : b.colours) c = colours.read();
  }
  return charge(lanes, qk);
}

long long GoldenKernels::run(std::vector<CompositorBurst>& lanes,
                             tlm_utils::tlm_quantumkeeper& qk) {
  for (CompositorBurst& b : lanes) {
    hls::stream<hw::CompositorBeat> beats("beats");
    hls::stream<hw::Rgba16> rays("rays");
    for (const auto& beat : b.beats) beats.write(beat);
    hw::compositor(beats, rays, static_cast<int>(b.beats.size()));
    b.rays.resize(b.beats.size());
    for (auto& r : b.rays) r = rays.read();
  }
  return charge(lanes, qk);
}

long long GoldenKernels::run(std::vector<ResamplerBurst>& lanes, tlm_utils::tlm_quantumkeeper& qk) {
  for (ResamplerBurst& b : lanes) {
    hls::stream<hw::MergeWindow> windows("windows");
    hls::stream<hw::Rgba16> rays("rays");
    for (const auto& w : b.windows) windows.write(w);
    hw::resampler(windows, rays, static_cast<int>(b.windows.size()));
    b.rays.resize(b.windows.size());
    for (auto& r : b.rays) r = rays.read();
  }
  return charge(lanes, qk);
}

}  // namespace erp::tlm_model
