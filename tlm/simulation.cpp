#include "tlm/simulation.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include "host/registers.h"
#include "host/sections.h"
#include "reference/error.h"
#include "reference/warp.h"
#include "tlm/frame_placement.h"
#include "tlm/host_driver.h"
#include "tlm/register_map.h"
#include "tlm/report.h"
#include "tlm/volume_layout.h"

namespace erp::tlm_model {
namespace {

std::uint64_t aligned(std::uint64_t bytes, std::uint64_t to) { return (bytes + to - 1) / to * to; }

struct HostSide {
  FrameSetup setup;
  hw::FrameRegisters regs;
  std::vector<host::Section> sections;
};

void check_design(const DesignPoint& d, const hw::PipelineParams& p, const SimOptions& sim) {
  if (d.pes < 1 || d.pes > static_cast<int>(p.max_pes)) {
    throw InputError("--pes must be in [1, " + std::to_string(static_cast<int>(p.max_pes)) + "]");
  }
  if (sim.orbit < 1 || sim.orbit > 360) throw InputError("--orbit must be in [1, 360]");
  if (sim.elevations_deg.size() > 16) throw InputError("--elevations takes at most 16 angles");
  for (const double e : sim.elevations_deg) {
    if (!(e > -90 && e < 90)) {
      std::ostringstream angle;
      angle << e;
      throw InputError("--elevations: " + angle.str() + " degrees is outside (-90, 90)");
    }
  }
  if (sim.fault == FaultPlan::Kind::kLink && d.pes < 2) {
    throw InputError("--inject-fault link needs at least 2 PEs (one PE has no links)");
  }
  if (sim.fault == FaultPlan::Kind::kOwner && d.pes < 3) {
    throw InputError("--inject-fault owner needs at least 3 PEs (a wrong neighbour to send to)");
  }
  if (!(sim.stall_probability >= 0 && sim.stall_probability <= 1)) {
    throw InputError("--stall must be in [0, 1]");
  }
  if (sim.target_fps < 0 || sim.target_fps > 100000)
    throw InputError("--fps must be in [0, 100000]");
}

// A window the compositing buffer cannot hold is refused up front, naming the structure.
void check_windows(const hw::FrameRegisters& regs, const DesignPoint& d) {
  for (const hw::RegionRegisters& r : regs.regions) {
    const int cx = window_capacity(d, regs.dims[0]), cy = window_capacity(d, regs.dims[1]);
    if (r.x.count > cx || r.y.count > cy) {
      throw InputError("this view needs a ray window of " + std::to_string(r.x.count) + "x" +
                       std::to_string(r.y.count) + " rays; the compositing buffer holds " +
                       std::to_string(cx) + "x" + std::to_string(cy) +
                       " (window_rays_per_axis in constraints/pipeline.json)");
    }
  }
}

}  // namespace

ViewSpec orbit_view(const ViewSpec& view, int n, int frames) {
  if (frames <= 1 || n == 0) return view;
  const double angle = 2 * M_PI * n / frames;
  const Vec3 axis = normalized(view.up);
  const Vec3 r = view.eye - view.look_at;
  // Rodrigues' rotation of the eye about the up axis through the look-at point.
  const Vec3 turned = std::cos(angle) * r + std::sin(angle) * cross(axis, r) +
                      (dot(axis, r) * (1 - std::cos(angle))) * axis;
  ViewSpec v = view;
  v.eye = view.look_at + turned;
  return v;
}

ViewSpec elevated_view(const ViewSpec& view, double elevation_deg) {
  if (elevation_deg == 0) return view;
  const Vec3 r = view.eye - view.look_at;
  const Vec3 side = cross(view.up, r);
  if (norm(side) < 1e-9 * norm(r) * norm(view.up)) {
    throw InputError("--elevations: the eye lies on the up axis; there is no way up from there");
  }
  const Vec3 axis = normalized(side);
  const double angle = -elevation_deg * M_PI / 180;  // right-handed about up x r: towards up
  const Vec3 turned = std::cos(angle) * r + std::sin(angle) * cross(axis, r) +
                      (dot(axis, r) * (1 - std::cos(angle))) * axis;
  ViewSpec v = view;
  v.eye = view.look_at + turned;
  return v;
}

std::vector<ViewSpec> orbit_views(const ViewSpec& view, int frames,
                                  const std::vector<double>& elevations_deg) {
  std::vector<ViewSpec> views;
  const std::vector<double> elevations =
      elevations_deg.empty() ? std::vector<double>{0} : elevations_deg;
  for (const double e : elevations) {
    const ViewSpec raised = elevated_view(view, e);
    for (int n = 0; n < frames; ++n) views.push_back(orbit_view(raised, n, frames));
  }
  return views;
}

SimResult run_simulation(const Scene& scene, const RenderOptions& options,
                         const hw::Formats& formats, const SimOptions& sim, ThreadPool& pool) {
  static bool elaborated = false;
  if (elaborated) throw std::logic_error("run_simulation: one SystemC simulation per process");
  const auto wall_start = std::chrono::steady_clock::now();
  SimResult result;
  DesignPoint& design = result.design;
  design = make_design_point(sim.params, formats, scene.volume.dims);
  check_design(design, sim.params, sim);
  resolve_sections(design);
  std::map<std::string, Capacity> caps = capacities(design);
  for (const auto& [name, bits] : sim.capacity_bits) {
    auto it = caps.find(name);
    if (it == caps.end()) throw InputError("--capacity: no structure '" + name + "'");
    it->second.bits_each = bits;
  }

  // The host side of every frame: plan, registers, tables.
  const TransferFunction tf = TransferFunction::from_spec(scene.tf);
  const auto tables = host::make_tables(tf, options.phong, formats);
  const std::vector<std::uint32_t> table_words = encode_tables(*tables, formats);
  std::vector<HostSide> host_side;
  VolumeLayout layout(scene.volume.dims, design.layout, design.brick, design.dram_voxel_bytes());
  const std::uint64_t parts_start =
      aligned(layout.bytes(), static_cast<std::uint64_t>(design.dram.burst_bytes));
  std::uint64_t dram_bytes = parts_start;
  std::vector<HostFrame> frames;
  const std::vector<ViewSpec> views = orbit_views(scene.view, sim.orbit, sim.elevations_deg);
  for (const ViewSpec& view : views) {
    const Camera camera = make_camera(view);
    HostSide h{
        {camera, tf, make_plan(scene.volume.dims, scene.volume.spacing, camera, options.method),
         RenderVolume{}, 0.0},
        {},
        {}};
    h.regs = host::make_registers(h.setup.plan, h.setup.camera, options, formats);
    check_windows(h.regs, design);
    FramePlacement placed = place_frame(h.regs, design, parts_start, table_words);
    h.sections = std::move(placed.sections);
    dram_bytes = std::max(dram_bytes, placed.end);
    frames.push_back(std::move(placed.host));
    host_side.push_back(std::move(h));
  }
  const hw::VoxelMemory volume = host::quantise_index_volume(scene.volume, scene.window, formats);
  elaborated = true;

  sc_core::sc_report_handler::set_actions("/IEEE_Std_1666/deprecated", sc_core::SC_DO_NOTHING);
  sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  tlm_utils::tlm_quantumkeeper::set_global_quantum(sc_core::sc_time(100, sc_core::SC_US));
  Dram dram("dram", dram_bytes, design.dram);
  ControlBlock control("control");
  PeArray array("array", design, layout, control, dram);
  HostDriver host_driver("host", volume, layout, std::move(frames), formats.accum_bits,
                         design.ray_bytes(), control);
  host_driver.dram.bind(dram.socket);
  host_driver.control.bind(control.socket);
  array.fault.kind = sim.fault;
  array.stall_probability = sim.stall_probability;
  array.seed = sim.seed;
  array.part_bases = [&](const hw::FrameRegisters& regs) {
    return part_bases(regs, parts_start, design.ray_bytes(), design.dram.burst_bytes);
  };
  std::vector<FrameCounters> counters;
  array.on_done = [&](int, const FrameCounters& c) { counters.push_back(c); };
  if (sim.progress) {
    array.progress = [&](int slice, int slices) {
      sim.progress(static_cast<int>(counters.size()), static_cast<int>(views.size()), slice,
                   slices);
    };
  }
  // The faults fire near the eye (back to front: a few slices before the last; front to back: a
  // few after the first), where nothing lies in front to hide them.
  sc_core::sc_trace_file* trace = nullptr;
  if (!sim.trace_path.empty()) {
    std::string base = sim.trace_path;
    if (base.size() > 4 && base.compare(base.size() - 4, 4, ".vcd") == 0)
      base.resize(base.size() - 4);
    trace = sc_core::sc_create_vcd_trace_file(base.c_str());
    array.trace(trace);
  }
  array.fault.slice = options.order == Order::kBackToFront ? host_side.front().regs.dims[2] - 3 : 2;
  sc_core::sc_start();
  if (trace) sc_core::sc_close_vcd_trace_file(trace);
  if (counters.size() != host_side.size()) {
    throw std::runtime_error("simulation ended before every frame was done");
  }

  result.uploads = host_driver.counters().uploads;
  result.upload_bytes = host_driver.counters().upload_bytes;
  for (std::size_t f = 0; f < host_side.size(); ++f) {
    SimFrame sf;
    sf.view = views[f];
    sf.frame.baseplane_words.assign(host_driver.baseplanes()[f].begin(),
                                    host_driver.baseplanes()[f].end());
    finish_golden_frame(sf.frame, host_side[f].setup, formats, pool);
    sf.frame.frame.result.samples = counters[f].samples;
    sf.counters = counters[f];
    sf.strips = static_cast<int>(host_side[f].sections.size());
    for (const host::Section& strip : host_side[f].sections) {
      for (const hw::RegionRegisters& r : strip.regs.regions) {
        sf.strip_ray_rows = std::max(sf.strip_ray_rows, r.y.count);
      }
    }
    result.frames.push_back(std::move(sf));
  }
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.report = make_report(result, caps, sim);
  // Rule 5: a structure past its declared capacity is a model error, never a silent resize.
  for (const auto& [name, cap] : caps) {
    const long long used = result.report["memory"][name]["high_water_bits"].get<long long>();
    if (used > cap.bits_each) {
      throw InputError("the " + name + " needs " + std::to_string(used) +
                       " bits; its capacity is " + std::to_string(cap.bits_each) +
                       " (a design-point limit; see --capacity)");
    }
  }
  return result;
}

}  // namespace erp::tlm_model
