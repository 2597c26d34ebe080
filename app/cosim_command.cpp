#include "app/cosim_command.h"

#include <cstdio>
#include <memory>

#include "app/sim_command.h"
#include "reference/error.h"

#ifdef ERP_HAVE_RTL
#include "testbench/cosim/rtl_kernels.h"
#endif

namespace erp::app {
namespace {

struct CosimArgs {
  SimArgs sim;
  std::string rtl;
  double pin_rate = 1;
};

#ifdef ERP_HAVE_RTL
// The RTL is built for the widths in constraints/formats.json and slices the sampler's banks
// hold; anything else is refused before a model is built.
void check_rtl_frame(const hw::FrameRegisters& regs, const cosim::StageSet& stages) {
  for (const hw::FormatField& field : hw::kFormatFields) {
    if (regs.formats.*field.member != hw::kDefaultFormats.*field.member) {
      throw InputError(
          std::string("--bits: the RTL is built for ") + field.name + " = " +
          std::to_string(hw::kDefaultFormats.*field.member) +
          " (constraints/formats.json); cosim cannot change it with --bits or --constraints");
    }
  }
  const bool sampler = stages[static_cast<int>(tlm_model::Stage::kSampler)];
  if (sampler && (regs.dims[0] > hw::kMaxSliceSide || regs.dims[1] > hw::kMaxSliceSide)) {
    throw InputError("the sampler RTL holds slices up to " + std::to_string(hw::kMaxSliceSide) +
                     "x" + std::to_string(hw::kMaxSliceSide) + " voxels; this view's slices are " +
                     std::to_string(regs.dims[0]) + "x" + std::to_string(regs.dims[1]));
  }
}

void run_cosim(const CosimArgs& args) {
  const cosim::StageSet stages = cosim::parse_stage_set(args.rtl);
  if (!(args.pin_rate > 0 && args.pin_rate <= 1)) throw InputError("--pin-rate must be in (0, 1]");
  cosim::RtlKernels* rtl = nullptr;
  SimExtension extension;
  extension.make_kernels = [&](const hw::FrameRegisters& regs,
                               const tlm_model::PipelineConfig& config) {
    check_rtl_frame(regs, stages);
    auto kernels = std::make_unique<cosim::RtlKernels>(stages, config.pes, config.params,
                                                       args.pin_rate, args.sim.seed);
    rtl = kernels.get();
    return std::unique_ptr<tlm_model::StageKernels>(std::move(kernels));
  };
  extension.finish = [&](const tlm_model::SimResult& r, nlohmann::json& report) {
    report["rtl"] = rtl->report();
    report["rtl"]["stages_requested"] = args.rtl;
    report["rtl"]["pin_rate"] = args.pin_rate;
    const nlohmann::json& s = r.report["stages"];
    for (auto it = s.begin(); it != s.end(); ++it) {
      if (!it->is_object() || it->value("model", "") != "rtl") continue;
      if ((*it)["bursts"].get<long long>() == 0) continue;  // nothing to do in this frame
      std::fprintf(stderr, "erp cosim: %-10s RTL %lld cycles, TLM estimate %lld (%+.2f%%)\n",
                   it.key().c_str(), (*it)["cycles"].get<long long>(),
                   (*it)["tlm_estimate_cycles"].get<long long>(),
                   100 * ((*it)["cycles_over_estimate"].get<double>() - 1));
    }
    const nlohmann::json& total = report["rtl"]["total"];
    std::fprintf(stderr, "erp cosim: RTL simulated %lld cycles in %.2f s (%.2f M cycles/s)\n",
                 total["cycles"].get<long long>(), total["wall_seconds"].get<double>(),
                 total["cycles_per_second"].get<double>() / 1e6);
  };
  run_sim(args.sim, "cosim", extension);
}
#else
void run_cosim(const CosimArgs&) {
  throw InputError("this erp was built without the RTL (ERP_BUILD_RTL=OFF); cosim needs it");
}
#endif

}  // namespace

void add_cosim_command(CLI::App& app) {
  auto args = std::make_shared<CosimArgs>();
  args->sim.out = "erp_cosim.png";
  CLI::App* cmd = app.add_subcommand(
      "cosim", "Run a frame through the SystemC pipeline with kernels as Verilated RTL");
  cmd->add_option("--rtl", args->rtl,
                  "Kernels to run as RTL: stepper, sampler, shader, compositor, resampler "
                  "(comma-separated) or all")
      ->required();
  cmd->add_option("--pin-rate", args->pin_rate,
                  "Random back-pressure on the RTL's stream pins: each cycle a transactor offers a "
                  "beat or is ready with this probability, seeded by --seed (1: full rate)")
      ->capture_default_str();
  add_sim_options(*cmd, args->sim);
  cmd->callback([args] { run_cosim(*args); });
}

}  // namespace erp::app
