#pragma once
// The pipeline's kernels as Verilated SystemC models of hls/rtl/: the chosen stages run as RTL
// (two ray steppers, one per axis; a sampler, shader, compositor and resampler per PE), the
// others as the golden kernels. Each burst goes through the transactors as pin activity; the
// time it takes is the RTL's cycles at the pipeline clock.

#include <array>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "tlm/stage_kernels.h"

namespace erp::cosim {

using StageSet = std::array<bool, tlm_model::kStageCount>;

// "all" or a comma-separated list of stage names; throws InputError naming a bad one.
StageSet parse_stage_set(const std::string& text);

// The RTL is built for the widths of constraints/formats.json: throws InputError naming the
// first field `formats` changes.
void check_rtl_formats(const hw::Formats& formats);

class Lane;
class Pacer;
class StepperLane;
class SamplerLane;
class ShaderLane;
class CompositorLane;
class ResamplerLane;

class RtlKernels : public tlm_model::StageKernels {
 public:
  // Builds the models; call before sc_start (SystemC elaborates them then). `pin_rate` < 1 puts
  // random back-pressure on every stream port: each cycle a transactor offers a beat or is
  // ready with that probability (seeded by `seed`).
  RtlKernels(const StageSet& rtl, int pes, const hw::PipelineParams& params,
             const hw::Formats& formats, double pin_rate = 1, std::uint64_t seed = 1);
  ~RtlKernels() override;

  bool is_rtl(tlm_model::Stage stage) const override { return rtl_[static_cast<int>(stage)]; }
  // Every instance's clock, reset, control and stream pins.
  void trace(sc_core::sc_trace_file* f) override;
  long long load_tables(const hw::ShaderTables& tables, const hw::ShaderRegisters& regs,
                        tlm_utils::tlm_quantumkeeper& qk) override;
  long long run(std::vector<tlm_model::StepperBurst>& lanes,
                tlm_utils::tlm_quantumkeeper& qk) override;
  long long run(std::vector<tlm_model::SamplerBurst>& lanes,
                tlm_utils::tlm_quantumkeeper& qk) override;
  long long run(std::vector<tlm_model::ShaderBurst>& lanes,
                tlm_utils::tlm_quantumkeeper& qk) override;
  long long run(std::vector<tlm_model::CompositorBurst>& lanes,
                tlm_utils::tlm_quantumkeeper& qk) override;
  long long run(std::vector<tlm_model::ResamplerBurst>& lanes,
                tlm_utils::tlm_quantumkeeper& qk) override;

  // Per RTL stage: pipeline cycles clocked, the sum over its instances, and the wall time spent
  // simulating them; and the totals with cycles per wall second.
  nlohmann::json report() const;

 private:
  struct Speed {
    long long cycles = 0, lane_cycles = 0;
    double seconds = 0;
  };
  template <typename LaneT, typename Burst>
  long long run_rtl(tlm_model::Stage stage, std::vector<std::unique_ptr<LaneT>>& models,
                    std::vector<Burst>& bursts, tlm_utils::tlm_quantumkeeper& qk);

  std::vector<Lane*> all_lanes() const;

  StageSet rtl_;
  hw::PipelineParams params_;
  sc_core::sc_time period_;
  tlm_model::GoldenKernels golden_;
  std::vector<std::unique_ptr<StepperLane>> steppers_;
  std::vector<std::unique_ptr<SamplerLane>> samplers_;
  std::vector<std::unique_ptr<ShaderLane>> shaders_;
  std::vector<std::unique_ptr<CompositorLane>> compositors_;
  std::vector<std::unique_ptr<ResamplerLane>> resamplers_;
  std::unique_ptr<Pacer> pacer_;
  std::array<Speed, tlm_model::kStageCount> speed_{};
  Speed tables_;
};

}  // namespace erp::cosim
