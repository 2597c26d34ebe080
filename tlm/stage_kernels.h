#pragma once
// The pipeline's kernels one burst at a time, for co-simulation: each call hands a burst of
// beats to every instance ("lane") of one kernel, the lanes running side by side (one per PE,
// or one per axis for the stepper), and returns when every lane has delivered. The golden
// implementation runs the Vitis tops and annotates the TLM timing model's estimate; an RTL
// implementation drives Verilated models and spends the simulated time they take.

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <systemc>
#include <vector>

#include "erp/pipeline.h"
#include "hls/golden/golden.h"

namespace tlm_utils {
class tlm_quantumkeeper;
}

namespace erp::tlm_model {

enum class Stage { kStepper, kSampler, kShader, kCompositor, kResampler };
inline constexpr int kStageCount = 5;
const char* stage_name(Stage stage);
// "stepper", "sampler", "shader", "compositor", "resampler"; false for anything else.
bool parse_stage(const std::string& name, Stage& stage);

struct StepperBurst {
  hw::AxisRegisters regs;
  int slices = 0;
  std::vector<hw::AxisPosition> positions;  // out: regs.rays per slice, slice by slice
};
struct SamplerBurst {
  const std::uint16_t* slice = nullptr;  // nx * ny voxel words, loaded before the requests
  int nx = 0, ny = 0;
  std::vector<hw::SamplerRequest> requests;
  std::vector<std::uint16_t> samples;  // out
};
struct ShaderBurst {
  std::vector<hw::ShaderRequest> requests;
  std::vector<hw::Rgba16> colours;  // out
};
struct CompositorBurst {
  std::vector<hw::CompositorBeat> beats;
  std::vector<hw::Rgba16> rays;  // out
};
struct ResamplerBurst {
  std::vector<hw::MergeWindow> windows;
  std::vector<hw::Rgba16> rays;  // out
};

// The TLM timing model's cycles for one lane's burst: a beat every initiation interval plus the
// kernel's pipeline depth; the sampler first loads its slice at one voxel per clock.
long long estimate_cycles(const hw::PipelineParams& k, const StepperBurst& b);
long long estimate_cycles(const hw::PipelineParams& k, const SamplerBurst& b);
long long estimate_cycles(const hw::PipelineParams& k, const ShaderBurst& b);
long long estimate_cycles(const hw::PipelineParams& k, const CompositorBurst& b);
long long estimate_cycles(const hw::PipelineParams& k, const ResamplerBurst& b);
// Cycles to load the shader's tables through its table port (one entry per clock).
long long estimate_table_cycles(const hw::Formats& f);

class StageKernels {
 public:
  virtual ~StageKernels() = default;
  virtual bool is_rtl(Stage stage) const = 0;
  // Adds the kernels' pins, if they have any, to a VCD trace.
  virtual void trace(sc_core::sc_trace_file*) {}
  // Before the frame: the shader tables and registers, into every shader lane.
  virtual long long load_tables(const hw::ShaderTables& tables, const hw::ShaderRegisters& regs,
                                tlm_utils::tlm_quantumkeeper& qk) = 0;
  // One burst per lane; the cycles until the last lane finished.
  virtual long long run(std::vector<StepperBurst>& lanes, tlm_utils::tlm_quantumkeeper& qk) = 0;
  virtual long long run(std::vector<SamplerBurst>& lanes, tlm_utils::tlm_quantumkeeper& qk) = 0;
  virtual long long run(std::vector<ShaderBurst>& lanes, tlm_utils::tlm_quantumkeeper& qk) = 0;
  virtual long long run(std::vector<CompositorBurst>& lanes, tlm_utils::tlm_quantumkeeper& qk) = 0;
  virtual long long run(std::vector<ResamplerBurst>& lanes, tlm_utils::tlm_quantumkeeper& qk) = 0;
};

// The golden kernels (the Vitis tops over hls::stream), timed by the estimate.
class GoldenKernels : public StageKernels {
 public:
  GoldenKernels(const hw::PipelineParams& params, const hw::Formats& formats,
                double clock_period_ns);
  bool is_rtl(Stage) const override { return false; }
  long long load_tables(const hw::ShaderTables& tables, const hw::ShaderRegisters& regs,
                        tlm_utils::tlm_quantumkeeper& qk) override;
  long long run(std::vector<StepperBurst>& lanes, tlm_utils::tlm_quantumkeeper& qk) override;
  long long run(std::vector<SamplerBurst>& lanes, tlm_utils::tlm_quantumkeeper& qk) override;
  long long run(std::vector<ShaderBurst>& lanes, tlm_utils::tlm_quantumkeeper& qk) override;
  long long run(std::vector<CompositorBurst>& lanes, tlm_utils::tlm_quantumkeeper& qk) override;
  long long run(std::vector<ResamplerBurst>& lanes, tlm_utils::tlm_quantumkeeper& qk) override;

 private:
  // Annotates `cycles` of the pipeline clock; returns them.
  long long spend(long long cycles, tlm_utils::tlm_quantumkeeper& qk) const;
  template <typename Burst>
  long long charge(const std::vector<Burst>& lanes, tlm_utils::tlm_quantumkeeper& qk) const;

  hw::PipelineParams params_;
  hw::Formats formats_;  // the run's: the tables' sizes follow them
  double period_ns_;
  hw::ShaderRegisters shader_;  // the shader top's tables are its own, loaded by load_tables()
};

// What one kernel did over a frame: bursts, beats in, and its cycles as run next to the TLM
// model's estimate of the same bursts.
struct StageTally {
  bool rtl = false;
  long long bursts = 0, beats = 0, cycles = 0, estimated_cycles = 0;
};
using StageTallies = std::array<StageTally, kStageCount>;

inline std::size_t burst_beats(const StepperBurst& b) {
  return static_cast<std::size_t>(b.regs.rays) * b.slices;
}
inline std::size_t burst_beats(const SamplerBurst& b) { return b.requests.size(); }
inline std::size_t burst_beats(const ShaderBurst& b) { return b.requests.size(); }
inline std::size_t burst_beats(const CompositorBurst& b) { return b.beats.size(); }
inline std::size_t burst_beats(const ResamplerBurst& b) { return b.windows.size(); }

// Runs bursts through the kernels and tallies each stage's cycles next to the estimate.
class StageRunner {
 public:
  StageRunner(StageKernels& kernels, const hw::PipelineParams& params)
      : kernels_(kernels), params_(params) {
    for (int s = 0; s < kStageCount; ++s) tallies_[s].rtl = kernels.is_rtl(static_cast<Stage>(s));
  }
  template <typename Burst>
  void run(Stage stage, std::vector<Burst>& lanes, tlm_utils::tlm_quantumkeeper& qk) {
    StageTally& t = tallies_[static_cast<int>(stage)];
    long long estimate = 0;
    for (const Burst& b : lanes) {
      estimate = std::max(estimate, estimate_cycles(params_, b));
      t.beats += static_cast<long long>(burst_beats(b));
    }
    if (estimate == 0) return;  // every lane idle
    ++t.bursts;
    t.estimated_cycles += estimate;
    t.cycles += kernels_.run(lanes, qk);
  }
  StageKernels& kernels() { return kernels_; }
  const StageTallies& tallies() const { return tallies_; }

 private:
  StageKernels& kernels_;
  hw::PipelineParams params_;
  StageTallies tallies_;
};

}  // namespace erp::tlm_model
