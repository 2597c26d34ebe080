#include "tlm/staged_frame.h"

// <tlm.h> first: the quantum keeper needs SystemC declared.
#include <tlm.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include <chrono>
#include <systemc>

#include "hls/golden/engine.h"
#include "host/formats_text.h"
#include "host/registers.h"
#include "reference/stats.h"
#include "tlm/staged_slice.h"

namespace erp::tlm_model {
namespace {

class StagedFrame : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(StagedFrame);
  StagedFrame(sc_core::sc_module_name name, const hw::FrameRegisters& regs,
              const hw::ShaderTables& tables, const hw::VoxelMemory& volume, int pes,
              StageKernels& kernels, const hw::PipelineParams& params)
      : sc_core::sc_module(name),
        regs_(regs),
        tables_(tables),
        volume_(volume),
        pes_(pes),
        kernels_(kernels),
        runner_(kernels, params),
        engine_(regs, tables, volume) {
    SC_THREAD(run);
  }

  hw::RayWindow baseplane;
  long long samples = 0, table_cycles = 0;
  sc_core::sc_time end;
  const StageTallies& tallies() const { return runner_.tallies(); }

 private:
  void run() {
    tlm_utils::tlm_quantumkeeper qk;
    qk.reset();
    table_cycles = kernels_.load_tables(tables_, regs_.shader, qk);
    // Every merge runs through the resampler: output ray k on PE k mod P.
    engine_.set_merge_kernel([&](const std::vector<hw::MergeWindow>& windows, hw::Rgba16* rays) {
      std::vector<ResamplerBurst> lanes(static_cast<std::size_t>(pes_));
      for (std::size_t k = 0; k < windows.size(); ++k)
        lanes[k % pes_].windows.push_back(windows[k]);
      runner_.run(Stage::kResampler, lanes, qk);
      for (std::size_t k = 0; k < windows.size(); ++k) rays[k] = lanes[k % pes_].rays[k / pes_];
    });
    hw::SliceWork work;
    const std::size_t voxels = static_cast<std::size_t>(volume_.dims[0]) * volume_.dims[1];
    for (int step = 0; step < engine_.regions(); ++step) {
      const int region = engine_.region_at(step);
      const hw::RegionRegisters& r = regs_.regions[region];
      engine_.begin_region(region);
      const int slices = engine_.slice_count(region);
      std::vector<StepperBurst> axes(2);
      axes[0].regs = r.step_x, axes[1].regs = r.step_y;
      axes[0].slices = axes[1].slices = slices;
      runner_.run(Stage::kStepper, axes, qk);
      for (int n = 0; n < slices; ++n) {
        work.z = engine_.slice_at(region, n);
        work.x.assign(axes[0].positions.begin() + static_cast<std::ptrdiff_t>(n) * r.x.count,
                      axes[0].positions.begin() + static_cast<std::ptrdiff_t>(n + 1) * r.x.count);
        work.y.assign(axes[1].positions.begin() + static_cast<std::ptrdiff_t>(n) * r.y.count,
                      axes[1].positions.begin() + static_cast<std::ptrdiff_t>(n + 1) * r.y.count);
        hw::find_in_volume_window(work);
        if (work.rows() == 0) continue;
        if (regs_.shader.phong) {
          work.gx.resize(voxels), work.gy.resize(voxels), work.gz.resize(voxels);
          hw::gradient_rows(volume_, work.z, 0, volume_.dims[1], work);
        }
        samples += composite_slice(regs_, tables_, volume_, work, engine_, pes_, runner_, qk);
      }
      engine_.end_region();
    }
    baseplane = engine_.finish();
    qk.sync();
    end = sc_core::sc_time_stamp();
  }

  const hw::FrameRegisters& regs_;
  const hw::ShaderTables& tables_;
  const hw::VoxelMemory& volume_;
  int pes_;
  StageKernels& kernels_;
  StageRunner runner_;
  hw::FrameEngine engine_;
};

nlohmann::json stages_json(const StageTallies& tallies, long long table_cycles) {
  nlohmann::json stages = nlohmann::json::object();
  for (int s = 0; s < kStageCount; ++s) {
    const StageTally& t = tallies[s];
    stages[stage_name(static_cast<Stage>(s))] = {
        {"model", t.rtl ? "rtl" : "golden"},
        {"bursts", t.bursts},
        {"beats", t.beats},
        {"cycles", t.cycles},
        {"tlm_estimate_cycles", t.estimated_cycles},
        {"cycles_over_estimate",
         t.estimated_cycles > 0 ? static_cast<double>(t.cycles) / t.estimated_cycles : 0.0}};
  }
  stages["shader_table_load_cycles"] = table_cycles;
  return stages;
}

}  // namespace

StagedResult run_staged_frame(const Scene& scene, const RenderOptions& options,
                              const hw::Formats& formats, StagedOptions staged, ThreadPool& pool) {
  static bool elaborated = false;
  if (elaborated) throw std::logic_error("run_staged_frame: one SystemC simulation per process");
  elaborated = true;
  const auto wall_start = std::chrono::steady_clock::now();
  StagedResult result;
  const FrameSetup setup = prepare_frame(scene, options, pool);
  const hw::FrameRegisters regs = host::make_registers(setup.plan, setup.camera, options, formats);
  const auto tables = host::make_tables(setup.tf, options.phong, formats);
  const hw::VoxelMemory volume = host::quantise_volume(setup.volume, formats);
  result.kernels = staged.make_kernels(regs);

  sc_core::sc_report_handler::set_actions("/IEEE_Std_1666/deprecated", sc_core::SC_DO_NOTHING);
  sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  tlm_utils::tlm_quantumkeeper::set_global_quantum(sc_core::sc_time(1, sc_core::SC_US));
  StagedFrame frame("frame", regs, *tables, volume, staged.pes, *result.kernels, staged.params);
  sc_core::sc_trace_file* trace = nullptr;
  if (!staged.trace_path.empty()) {
    std::string base = staged.trace_path;
    if (base.size() > 4 && base.compare(base.size() - 4, 4, ".vcd") == 0)
      base.resize(base.size() - 4);
    trace = sc_core::sc_create_vcd_trace_file(base.c_str());
    result.kernels->trace(trace);
  }
  sc_core::sc_start();
  if (trace) sc_core::sc_close_vcd_trace_file(trace);

  host::GoldenFrame& g = result.frame;
  g.baseplane_words = std::move(frame.baseplane);
  finish_golden_frame(g, setup, formats, pool);
  g.frame.result.samples = frame.samples;
  result.tallies = frame.tallies();
  result.table_cycles = frame.table_cycles;
  result.samples = frame.samples;
  result.cycles =
      static_cast<long long>(frame.end.to_seconds() * staged.params.clock_mhz * 1e6 + 0.5);
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.report = {{"pes", staged.pes},
                   {"clock_mhz", staged.params.clock_mhz},
                   {"cycles", result.cycles},
                   {"samples", result.samples},
                   {"stages", stages_json(result.tallies, result.table_cycles)},
                   {"content_hash", host::content_hash_json(g)},
                   {"formats", host::formats_json(formats)},
                   {"plan", plan_json(setup.plan)},
                   {"wall_seconds", result.wall_seconds}};
  return result;
}

}  // namespace erp::tlm_model
