#include "app/cosim_command.h"

#include <cstdio>
#include <memory>

#include "app/model_options.h"
#include "app/scene_options.h"
#include "reference/error.h"
#include "reference/image.h"
#include "tlm/design_point.h"
#include "tlm/staged_frame.h"
#ifdef ERP_HAVE_RTL
#include "testbench/cosim/rtl_array.h"
#include "testbench/cosim/rtl_kernels.h"
#endif

namespace erp::app {
namespace {

struct CosimArgs {
  SceneOptions scene;
  ModelOptions model;
  SectionOptions sections;
  std::string out = "erp_cosim.png", baseplane, report, trace, rtl, fault, dram_layout;
  int pes = 1, threads = 0;
  double clock_mhz = 0, pin_rate = 1;
  unsigned long long seed = 1;
};

#ifdef ERP_HAVE_RTL
// The RTL is built for the widths in constraints/formats.json and slices the sampler's banks
// hold; anything else is refused before a model is built.
void check_rtl_frame(const hw::FrameRegisters& regs, const cosim::StageSet& stages) {
  cosim::check_rtl_formats(regs.formats);
  const bool sampler = stages[static_cast<int>(tlm_model::Stage::kSampler)];
  if (sampler && (regs.dims[0] > hw::kMaxSliceSide || regs.dims[1] > hw::kMaxSliceSide)) {
    throw InputError("the sampler RTL holds slices up to " + std::to_string(hw::kMaxSliceSide) +
                     "x" + std::to_string(hw::kMaxSliceSide) + " voxels; this view's slices are " +
                     std::to_string(regs.dims[0]) + "x" + std::to_string(regs.dims[1]));
  }
}

// The whole array as one RTL model behind the structural model's ports.
void run_array_cosim(const CosimArgs& args, const RenderOptions& options,
                     const hw::Formats& formats, const hw::PipelineParams& params) {
  cosim::ArrayCosimOptions opts;
  opts.params = params;
  opts.params.pes = static_cast<double>(args.pes);
  opts.pin_rate = args.pin_rate;
  opts.seed = args.seed;
  opts.trace_path = args.trace;
  opts.fault = args.fault == "bank"   ? cosim::ArrayCosimOptions::Fault::kBank
               : args.fault == "link" ? cosim::ArrayCosimOptions::Fault::kLink
                                      : cosim::ArrayCosimOptions::Fault::kNone;
  const Scene scene = args.scene.load();
  ThreadPool pool(args.threads);
  const cosim::ArrayCosimResult r = cosim::run_array_cosim(scene, options, formats, opts, pool);
  nlohmann::json report = r.report;
  report["source"] = scene.source;
  report["method"] = args.model.method;
  report["order"] = args.model.order;
  report["shading"] = args.model.shading;
  report["rtl"]["stages_requested"] = args.rtl;
  write_frame_outputs(r.frame.frame, args.out, args.baseplane, args.report, report);
  std::fprintf(stderr,
               "erp cosim: RTL array, %d PE(s): frame %lld cycles; simulated %lld cycles in %.2f s "
               "(%.2f M cycles/s) -> %s\n",
               args.pes, r.cycles, r.rtl_cycles, r.rtl_seconds,
               r.rtl_seconds > 0 ? r.rtl_cycles / r.rtl_seconds / 1e6 : 0.0, args.out.c_str());
}

void run_cosim(const CosimArgs& args) {
  const bool array = args.rtl == "array";
  const cosim::StageSet stages = array ? cosim::StageSet{} : cosim::parse_stage_set(args.rtl);
  if (!args.fault.empty() && !array) throw InputError("--inject-fault needs --rtl array");
  if (!args.fault.empty() && args.fault != "bank" && args.fault != "link") {
    throw InputError("--inject-fault '" + args.fault +
                     "': the RTL array takes bank (one bit of a buffer-bank ray flips) or link "
                     "(one bit of a migrating ray on the wire from PE 0 to PE 1)");
  }
  if (args.fault == "link" && args.pes < 2) {
    throw InputError("--inject-fault link needs --pes 2 or more: one PE has no links");
  }
  if (!(args.pin_rate > 0 && args.pin_rate <= 1)) throw InputError("--pin-rate must be in (0, 1]");
  if (args.pes < 1 || args.pes > 32) throw InputError("--pes must be in [1, 32]");
  if (args.threads < 0) throw InputError("--threads must be 0 (all cores) or more");
  const RenderOptions options = args.model.render_options();
  const hw::Formats formats = args.model.formats();
  check_image_writable(args.out);
  if (!args.baseplane.empty()) check_image_writable(args.baseplane);
  if (!args.trace.empty() &&
      (args.trace.size() < 5 || args.trace.substr(args.trace.size() - 4) != ".vcd")) {
    throw InputError("--trace '" + args.trace + "' must name a .vcd file");
  }
  tlm_model::StagedOptions staged;
  staged.params = args.model.pipeline();
  if (args.clock_mhz != 0) {
    if (!(args.clock_mhz > 0 && args.clock_mhz <= 10000)) {
      throw InputError("--clock-mhz must be in (0, 10000]");
    }
    staged.params.clock_mhz = args.clock_mhz;
  }
  if (!array && (!args.sections.sections.empty() || args.sections.sram_budget_mbit != 0 ||
                 !args.dram_layout.empty())) {
    throw InputError("--sections, --sram-budget-mbit and --dram-layout need --rtl array");
  }
  if (array) {
    args.sections.apply(staged.params);
    if (!args.dram_layout.empty()) {
      staged.params.dram_layout =
          tlm_model::parse_layout(args.dram_layout) == tlm_model::DramLayout::kBricked;
    }
    run_array_cosim(args, options, formats, staged.params);
    return;
  }
  staged.pes = args.pes;
  staged.trace_path = args.trace;
  cosim::RtlKernels* rtl = nullptr;
  staged.make_kernels = [&](const hw::FrameRegisters& regs) {
    check_rtl_frame(regs, stages);
    auto kernels = std::make_unique<cosim::RtlKernels>(stages, args.pes, staged.params,
                                                       regs.formats, args.pin_rate, args.seed);
    rtl = kernels.get();
    return std::unique_ptr<tlm_model::StageKernels>(std::move(kernels));
  };
  const Scene scene = args.scene.load();
  ThreadPool pool(args.threads);
  const tlm_model::StagedResult r =
      tlm_model::run_staged_frame(scene, options, formats, staged, pool);
  nlohmann::json report = r.report;
  report["source"] = scene.source;
  report["method"] = args.model.method;
  report["order"] = args.model.order;
  report["shading"] = args.model.shading;
  report["rtl"] = rtl->report();
  report["rtl"]["stages_requested"] = args.rtl;
  report["rtl"]["pin_rate"] = args.pin_rate;
  write_frame_outputs(r.frame.frame, args.out, args.baseplane, args.report, report);
  const nlohmann::json& s = report["stages"];
  for (auto it = s.begin(); it != s.end(); ++it) {
    if (!it->is_object() || it->value("model", "") != "rtl") continue;
    if ((*it)["bursts"].get<long long>() == 0) continue;  // nothing to do in this frame
    std::fprintf(stderr, "erp cosim: %-10s RTL %lld cycles, TLM estimate %lld (%+.2f%%)\n",
                 it.key().c_str(), (*it)["cycles"].get<long long>(),
                 (*it)["tlm_estimate_cycles"].get<long long>(),
                 100 * ((*it)["cycles_over_estimate"].get<double>() - 1));
  }
  const nlohmann::json& total = report["rtl"]["total"];
  std::fprintf(stderr,
               "erp cosim: %d PE(s), %lld cycles, %lld samples; RTL simulated %lld cycles in "
               "%.2f s (%.2f M cycles/s) -> %s\n",
               args.pes, r.cycles, r.samples, total["cycles"].get<long long>(),
               total["wall_seconds"].get<double>(), total["cycles_per_second"].get<double>() / 1e6,
               args.out.c_str());
}
#else
void run_cosim(const CosimArgs&) {
  throw InputError("this erp was built without the RTL (ERP_BUILD_RTL=OFF); cosim needs it");
}
#endif

}  // namespace

void add_cosim_command(CLI::App& app) {
  auto args = std::make_shared<CosimArgs>();
  CLI::App* cmd = app.add_subcommand(
      "cosim", "Run a frame through the kernels burst by burst, chosen ones as Verilated RTL");
  cmd->add_option("--rtl", args->rtl,
                  "Kernels to run as RTL: stepper, sampler, shader, compositor, resampler "
                  "(comma-separated) or all; or array: the whole PE array as one RTL model "
                  "(1 to 4 or 8 PEs, both orders; --sections S strips)")
      ->required();
  cmd->add_option("--pin-rate", args->pin_rate,
                  "Random back-pressure on the RTL's stream pins: each cycle a transactor offers a "
                  "beat or is ready with this probability, seeded by --seed (1: full rate)")
      ->capture_default_str();
  args->scene.add_to(*cmd);
  args->model.add_to(*cmd);
  args->sections.add_to(*cmd);
  cmd->add_option("--dram-layout", args->dram_layout,
                  "With --rtl array: the volume in DRAM, linear or bricked (default "
                  "constraints/pipeline.json)");
  cmd->add_option("--pes", args->pes, "Kernel instances per stage (PEs)")->capture_default_str();
  cmd->add_option("--clock-mhz", args->clock_mhz, "Clock (default constraints/pipeline.json)");
  cmd->add_option("--seed", args->seed, "Seed of the pin back-pressure")->capture_default_str();
  cmd->add_option("--inject-fault", args->fault,
                  "Verification aid, with --rtl array: bank (one bit of one buffer-bank ray flips "
                  "near the eye, through the banks' host port) or link (one bit of the first "
                  "migrating ray PE 0 sends PE 1 near the eye flips on the wire)");
  cmd->add_option("--out", args->out, "Output image")->capture_default_str();
  cmd->add_option("--baseplane", args->baseplane, "Also write the baseplane image");
  cmd->add_option("--report", args->report, "Cycles per stage, RTL speed and hashes as JSON");
  cmd->add_option("--trace", args->trace, "VCD of every RTL instance's pins");
  cmd->add_option("--threads", args->threads, "Threads for the host side (warp)")
      ->capture_default_str();
  cmd->callback([args] { run_cosim(*args); });
}

}  // namespace erp::app
