#include "tlm/simulation.h"

#include <chrono>
#include <cstdio>

#include "host/formats_text.h"
#include "host/registers.h"
#include "reference/error.h"
#include "reference/stats.h"
#include "reference/warp.h"
#include "tlm/host_driver.h"
#include "tlm/register_map.h"
#include "tlm/volume_memory.h"

namespace erp::tlm_model {
namespace {

nlohmann::json make_report(const SimOptions& sim, const PipelineCounters& c,
                           const hw::FrameRegisters& regs, const VolumeMemory& memory,
                           const ControlBlock& control, const host::GoldenFrame& frame,
                           double wall) {
  const hw::PipelineParams& k = sim.pipeline.params;
  const int P = sim.pipeline.pes;
  const double period_s = 1e-6 / k.clock_mhz;
  const double frame_cycles = (c.end_time - c.start_time).to_seconds() / period_s;
  const double frame_s = frame_cycles * period_s;
  const double fps = frame_s > 0 ? 1 / frame_s : 0;
  nlohmann::json utilisation = nlohmann::json::array();
  double busy_total = 0;
  for (long long b : c.pe_busy) {
    utilisation.push_back(frame_cycles > 0 ? b / frame_cycles : 0);
    busy_total += b;
  }
  const long long slice_bytes = static_cast<long long>(regs.dims[0]) * regs.dims[1] *
                                static_cast<long long>(k.voxel_word_bytes);
  const DramModel dram = DramModel::from(k);
  const double frame_dram = static_cast<double>(memory.bytes_read()) * k.voxel_word_bytes / 2;
  return {{"pes", P},
          {"clock_mhz", k.clock_mhz},
          {"slice_load", k.slice_load_overlapped ? "overlapped" : "serial"},
          {"cycles", static_cast<long long>(frame_cycles + 0.5)},
          {"frame_time_s", frame_s},
          {"frames_per_second", fps},
          {"samples", c.samples},
          {"samples_per_cycle", frame_cycles > 0 ? c.samples / frame_cycles : 0},
          {"pe",
           {{"utilisation", utilisation},
            {"mean_utilisation", frame_cycles > 0 ? busy_total / (P * frame_cycles) : 0},
            {"slot_cycles", c.slot_cycles},
            {"compute_cycles", c.compute_cycles},
            {"resample_cycles", c.resample_cycles},
            {"starved_cycles", c.starved_cycles},
            {"injected_stall_cycles", c.stall_cycles},
            {"fetcher_blocked_cycles", c.blocked_cycles}}},
          {"bytes",
           {{"volume_memory_read", static_cast<long long>(frame_dram)},
            {"volume_memory_read_transactions", memory.read_transactions()},
            {"volume_upload", memory.bytes_written()},
            {"control_registers", control.bytes_written()},
            {"baseplane_readback", c.baseplane_bytes},
            {"links", c.link_words},
            {"link_bytes_total",
             static_cast<long long>((c.migration_words + c.merge_words) * k.ray_word_bytes)},
            {"ray_migration_words", c.migration_words},
            {"merge_neighbour_words", c.merge_words},
            {"max_hop", c.max_hop}}},
          {"buffers",
           {{"slice_buffer_bytes", static_cast<long long>(k.slice_buffer_slices) * slice_bytes},
            {"slice_buffer_high_water_slices", c.slices_resident_max},
            {"slice_fetches", c.slice_fetches},
            {"fifo_depth", sim.pipeline.fifo_depth},
            {"fifo_high_water", c.fifo_max},
            {"compositing_window_rays_max", c.window_rays_max},
            {"compositing_bank_rays_high_water", c.bank_rays_max},
            {"compositing_buffer_bytes",
             static_cast<long long>((c.window_rays_max + P - 1) / P * P * k.ray_word_bytes)}}},
          {"dram",
           {{"sustained_bytes_per_second", dram.sustained_bytes_per_second()},
            {"needed_bytes_per_second_at_modelled_rate", frame_dram * fps},
            {"needed_bytes_per_second_at_30hz", frame_dram * 30}}},
          {"content_hash", host::content_hash_json(frame)},
          {"wall_seconds", wall},
          {"simulated_samples_per_wall_second", wall > 0 ? c.samples / wall : 0}};
}

nlohmann::json stages_json(const PipelineCounters& c) {
  nlohmann::json stages = nlohmann::json::object();
  for (int s = 0; s < kStageCount; ++s) {
    const StageTally& t = c.stages[s];
    stages[stage_name(static_cast<Stage>(s))] = {
        {"model", t.rtl ? "rtl" : "golden"},
        {"bursts", t.bursts},
        {"beats", t.beats},
        {"cycles", t.cycles},
        {"tlm_estimate_cycles", t.estimated_cycles},
        {"cycles_over_estimate",
         t.estimated_cycles > 0 ? static_cast<double>(t.cycles) / t.estimated_cycles : 0.0}};
  }
  stages["shader_table_load_cycles"] = c.table_cycles;
  return stages;
}

}  // namespace

void check_sim_options(const SimOptions& sim) {
  if (sim.pipeline.pes < 1 || sim.pipeline.pes > static_cast<int>(sim.pipeline.params.max_pes)) {
    throw InputError("--pes must be in [1, " + std::to_string(int(sim.pipeline.params.max_pes)) +
                     "]");
  }
  if (sim.pipeline.fifo_depth < 1 || sim.pipeline.fifo_depth > 4096) {
    throw InputError("--fifo-depth must be in [1, 4096]");
  }
  if (!(sim.pipeline.params.clock_mhz > 0 && sim.pipeline.params.clock_mhz <= 10000)) {
    throw InputError("--clock-mhz must be in (0, 10000]");
  }
}

SimResult run_simulation(const Scene& scene, const RenderOptions& options,
                         const hw::Formats& formats, const SimOptions& sim, ThreadPool& pool) {
  static bool elaborated = false;
  if (elaborated) throw std::logic_error("run_simulation: one SystemC simulation per process");
  elaborated = true;
  check_sim_options(sim);
  const auto wall_start = std::chrono::steady_clock::now();
  SimResult result;
  host::GoldenFrame& g = result.frame;
  const FrameSetup setup = prepare_frame(scene, options, pool);
  const hw::FrameRegisters regs = host::make_registers(setup.plan, setup.camera, options, formats);
  const auto tables = host::make_tables(setup.tf, options.phong, formats);
  const hw::VoxelMemory volume = host::quantise_volume(setup.volume, formats);
  const std::size_t baseplane_rays =
      static_cast<std::size_t>(regs.regions[0].x.count) * regs.regions[0].y.count;

  sc_core::sc_report_handler::set_actions("/IEEE_Std_1666/deprecated", sc_core::SC_DO_NOTHING);
  sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  tlm_utils::tlm_quantumkeeper::set_global_quantum(sc_core::sc_time(1, sc_core::SC_US));
  VolumeMemory memory("volume_memory", volume.words.size() * 2,
                      DramModel::from(sim.pipeline.params));
  ControlBlock control("control");
  PipelineConfig config = sim.pipeline;
  if (sim.make_kernels) {
    result.kernels = sim.make_kernels(regs, config);
    config.kernels = result.kernels.get();
  }
  Pipeline pipeline("pipeline", control, config);
  HostDriver host_driver("host", volume, encode_frame(regs), encode_tables(*tables, formats),
                         baseplane_rays, control);
  host_driver.memory.bind(memory.upload);
  host_driver.control.bind(control.socket);
  host_driver.baseplane.bind(pipeline.baseplane_port);
  pipeline.memory.bind(memory.socket);
  sc_core::sc_trace_file* trace = nullptr;
  if (!sim.trace_path.empty()) {
    std::string base = sim.trace_path;
    if (base.size() > 4 && base.compare(base.size() - 4, 4, ".vcd") == 0)
      base.resize(base.size() - 4);
    trace = sc_core::sc_create_vcd_trace_file(base.c_str());
    sc_core::sc_trace(trace, pipeline.fifo_level, "fifo_level");
    sc_core::sc_trace(trace, pipeline.current_slice, "fetched_slice");
    sc_core::sc_trace(trace, pipeline.samples_done, "samples");
    if (config.kernels) config.kernels->trace(trace);
  }
  sc_core::sc_start();
  if (trace) sc_core::sc_close_vcd_trace_file(trace);
  if (!sc_core::sc_end_of_simulation_invoked() && sc_core::sc_get_status() != sc_core::SC_STOPPED) {
    throw std::runtime_error("simulation ended before the frame was done");
  }

  g.baseplane_words = host_driver.baseplane_words();
  finish_golden_frame(g, setup, formats, pool);
  g.frame.result.samples = pipeline.counters().samples;
  result.counters = pipeline.counters();
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.report = make_report(sim, result.counters, regs, memory, control, g, result.wall_seconds);
  result.report["formats"] = host::formats_json(formats);
  result.report["plan"] = plan_json(setup.plan);
  if (config.kernels) result.report["stages"] = stages_json(result.counters);
  return result;
}

}  // namespace erp::tlm_model
