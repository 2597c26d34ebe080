#include "estimate/estimate.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <limits>

#include "erp/rtl_units.h"
#include "estimate/sram_macros.h"
#include "host/formats_text.h"
#include "reference/error.h"
#include "reference/phantom.h"
#include "reference/scene.h"
#include "reference/thread_pool.h"
#include "tlm/design_point.h"
#include "tlm/report.h"
#include "tlm/simulation.h"

namespace erp::estimate {
namespace {

using nlohmann::json;

ViewSpec paper_view_of(const std::array<int, 3>& v) {
  const PaperView p = paper_view(v);
  ViewSpec s;
  s.eye = p.eye, s.look_at = p.look_at, s.up = p.up, s.fov_deg = p.fov_deg;
  return s;
}

// The views --view worst-case takes the worst of: an orbit round the up axis (every 45
// degrees: the four side faces and the diagonals between them), the eyes beyond -y and +y, and
// the eyes beyond the eight corners (on the diagonals, as far beyond the corner as the face
// eyes are beyond their faces): they see the widest ray windows.
struct ViewRun {
  ViewSpec view;
  int orbit = 1;
};
std::vector<ViewRun> views_of(const EstimateRequest& r) {
  if (r.view == ViewKind::kExplicit) return {{r.explicit_view, 1}};
  const ViewSpec paper = paper_view_of(r.volume);
  if (r.view == ViewKind::kPaper) return {{paper, 1}};
  std::vector<ViewRun> runs{{paper, 8}};
  for (const double side : {-0.25, 1.25}) {
    ViewSpec v = paper;
    v.eye = {v.look_at.x, side * r.volume[1], v.look_at.z};
    v.up = {0, 0, 1};
    runs.push_back({v, 1});
  }
  const double beyond = 0.5 + 0.25 / std::sqrt(3.0);
  for (int corner = 0; corner < 8; ++corner) {
    ViewSpec v = paper;
    const double c[3] = {v.look_at.x, v.look_at.y, v.look_at.z};
    double e[3];
    for (int a = 0; a < 3; ++a) e[a] = c[a] + ((corner >> a) & 1 ? 1 : -1) * beyond * r.volume[a];
    v.eye = {e[0], e[1], e[2]};
    v.up = {0, 1, 0};
    runs.push_back({v, 1});
  }
  return runs;
}

Scene synthetic_scene(const std::array<int, 3>& dims) {
  // The model's cycles follow the geometry, not the voxels (a test holds erp sim to that on the
  // checker phantom), so the volume need not be generated: zeroed pages cost nothing to make.
  Scene s;
  s.volume.dims = dims;
  s.volume.allocate(VoxelType::kUint8);
  s.source = "estimate";
  s.is_phantom = true;
  s.window = {0, 255};
  s.tf = "checker";
  return s;
}

Scene checker_scene(const std::array<int, 3>& dims) {
  const int side = std::max({dims[0], dims[1], dims[2]});
  Scene s;
  s.volume = make_phantom("checker:" + std::to_string(side));
  if (dims[0] != side || dims[1] != side || dims[2] != side) {
    s.volume = crop_volume(s.volume, {0, 0, 0}, dims);
  }
  s.source = "checker:" + std::to_string(side);
  s.is_phantom = true;
  s.window = {s.volume.natural_range[0], s.volume.natural_range[1]};
  s.tf = "checker";
  return s;
}

// SystemC elaborates one simulation per process, so each run of the model happens in a child
// process that sends its report back over a pipe; an InputError comes back as its message.
json run_model(const Scene& scene, const EstimateRequest& r, const tlm_model::SimOptions& sim,
               int threads) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    close(fds[0]);
    std::string message;
    try {
      ThreadPool pool(threads);
      message =
          "R" + tlm_model::run_simulation(scene, r.render, r.formats, sim, pool).report.dump();
    } catch (const InputError& e) {
      message = std::string("E") + e.what();
    } catch (const std::exception& e) {
      message = std::string("X") + e.what();
    }
    for (std::size_t at = 0; at < message.size();) {
      const ssize_t n = write(fds[1], message.data() + at, message.size() - at);
      if (n <= 0) break;
      at += static_cast<std::size_t>(n);
    }
    close(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  std::string message;
  char buffer[65536];
  ssize_t n;
  while ((n = read(fds[0], buffer, sizeof buffer)) != 0) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    message.append(buffer, static_cast<std::size_t>(n));
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (message.empty()) throw std::runtime_error("the model's process ended without a report");
  if (message[0] == 'E') throw InputError(message.substr(1));
  if (message[0] == 'X') throw std::runtime_error(message.substr(1));
  return json::parse(message.substr(1));
}

// The model over every view; the worst frame's report, with the largest high-water marks of
// any run.
json simulate(const EstimateRequest& r, const Scene& base, const std::string& stage) {
  const std::vector<ViewRun> runs = views_of(r);
  int total = 0;
  for (const ViewRun& v : runs) total += v.orbit;
  int done = 0;
  json worst;
  std::map<std::string, long long> high_water;
  for (const ViewRun& v : runs) {
    Scene scene = base;
    scene.view = v.view;
    scene.view.width = scene.view.height = 64;  // the image is not the estimate's concern
    tlm_model::SimOptions sim;
    sim.params = r.params;
    sim.orbit = v.orbit;
    sim.target_fps = r.target_fps;
    sim.progress = [&](int frame, int, int slice, int slices) {
      if (r.progress) r.progress(stage, (done + frame) * slices + slice, total * slices);
    };
    const json report = run_model(scene, r, sim, r.threads);
    done += v.orbit;
    for (const auto& [name, m] : report["memory"].items()) {
      high_water[name] = std::max(high_water[name], m.value("high_water_bits", 0LL));
    }
    if (worst.is_null() ||
        report["frame"]["cycles"].get<long long>() > worst["frame"]["cycles"].get<long long>()) {
      worst = report;
    }
  }
  for (auto& [name, m] : worst["memory"].items()) m["high_water_bits"] = high_water[name];
  return worst;
}

// The model's structure an RTL memory holds (by its instance path in pe.sv), or "" for one the
// model's capacities do not name.
std::string structure_of(const std::string& memory) {
  static const std::vector<std::pair<std::string, std::string>> kParts = {
      {"bank.g_memory", "compositing_buffer"},
      {".own.words", "column_banks"},
      {".right.words", "neighbour_columns"},
      {".left.words", "neighbour_columns"},
      {".right_gradients.words", "neighbour_gradients"},
      {".gradients.words", "gradient_planes"},
      {"shading.", "shader_tables"}};
  for (const auto& [part, structure] : kParts) {
    if (memory.find(part) != std::string::npos) return structure;
  }
  return "";
}

// The array's units: each PE's own, P times (the PE and its three link ports: x - 1, x + 1 and
// the gradients), and those it has once.
const std::vector<std::pair<std::string, int>> kPerPe = {
    {"pe", 1}, {"link_port", 2}, {"gradient_link_port", 1}};
const std::vector<std::string> kOnce = {"distributor", "combine_unit"};

// Every unit of the array with its instances.
std::vector<std::pair<std::string, long long>> array_units(int pes) {
  std::vector<std::pair<std::string, long long>> units;
  for (const auto& [unit, n] : kPerPe) units.emplace_back(unit, static_cast<long long>(n) * pes);
  for (const std::string& unit : kOnce) units.emplace_back(unit, 1);
  return units;
}

double sram_um2(const json& memory, double per_bit) {
  double total = 0;
  for (const auto& [name, m] : memory.items()) total += m["bits_total"].get<double>() * per_bit;
  return total;
}

// The smallest P whose frame, run through the model with the rest of this design point, reaches
// the target rate at `fmax_mhz`, the fmax synthesised at this design point's P. A binary search
// over [1, 32], cycles falling as P grows; null if 32 PEs do not reach it.
json min_pes(const EstimateRequest& r, double fmax_mhz, int pes, double cycles) {
  const auto reaches = [&](int p) {
    double c = cycles;
    if (p != pes) {
      EstimateRequest q = r;
      q.params.pes = p;
      c = simulate(q, synthetic_scene(r.volume), "P = " + std::to_string(p))["frame"]["cycles"];
    }
    return fmax_mhz * 1e6 / c >= r.target_fps;
  };
  int lo = 1, hi = 32;
  if (!reaches(hi)) return nullptr;
  while (lo < hi) {
    const int mid = (lo + hi) / 2;
    if (reaches(mid)) {
      hi = mid;
    } else {
      lo = mid + 1;
    }
  }
  return lo;
}

// Each unit's parameters at this design point, as the RTL needs them to render its frames (the
// 8-PE array erp cosim runs at 256^3 in 16 strips is these): a slot holds a strip's voxel rows;
// the compositing buffer a strip's whole window, since ray_bank.sv addresses a ray by its window
// column in every PE (the capacities count the columns a PE owns: area.rtl_memory_by_structure
// gives both).
std::map<std::string, long long> unit_parameters(const std::string& unit,
                                                 const tlm_model::DesignPoint& d) {
  const int side = std::max({d.volume[0], d.volume[1], d.volume[2]});
  const int window = tlm_model::window_capacity(d, side);
  if (unit == "pe") {
    return {{"P", d.pes},
            {"MAX_COLUMNS", tlm_model::own_columns(d, side)},
            {"MAX_ROWS", tlm_model::section_voxel_rows(d, side)},
            {"MAX_RAYS", static_cast<long long>(window) * tlm_model::section_ray_rows(d, side)},
            {"MAX_WINDOW", window}};
  }
  if (unit == "distributor") return {{"P", d.pes}};
  // pe_array.sv's combine unit: a line is a grid row of the front window, 2 * window + 1 rays.
  if (unit == "combine_unit") return {{"MAX_LINE", 2 * window + 1}};
  if (unit == "link_port") return {{"WIDTH", 16}};
  if (unit == "gradient_link_port") return {{"WIDTH", 3 * d.gradient_bits()}};
  return {};
}

json paths_json(const std::vector<TimingPath>& paths) {
  json list = json::array();
  for (const auto& p : paths) {
    list.push_back({{"from", p.from}, {"to", p.to}, {"ns", p.ns}, {"cells", p.cells}});
  }
  return list;
}

json unit_json(const UnitResult& u) {
  return {{"cells", u.cells},
          {"flip_flops", u.flip_flops},
          {"memories", u.memories},
          {"logic_um2", u.logic_um2},
          {"critical_path_ns", u.critical_path_ns},
          {"worst_slack_ns", u.worst_slack_ns},
          {"fmax_mhz", u.fmax_mhz},
          {"critical_endpoint", u.critical_endpoint},
          {"critical_from", u.critical_from},
          {"critical_to", u.critical_to},
          {"register_path_ns", u.register_path_ns},
          {"register_fmax_mhz", u.register_fmax_mhz},
          {"worst_paths", paths_json(u.worst_paths)},
          {"synthesis_seconds", u.synthesis_seconds},
          {"cached", u.cached}};
}

const std::vector<std::string> kKernels = {
    "ray_stepper", "gradient_unit", "sampler",    "shader",     "sample_gate",
    "compositor",  "resampler",     "merge_unit", "split_unit", "combine_unit"};
const std::vector<std::string> kShared = {"pe", "link_port", "gradient_link_port", "distributor"};

const hw::RtlUnit& rtl_unit(const std::string& name) {
  const std::string module = name == "gradient_link_port" ? "link_port" : name;
  for (const hw::RtlUnit& u : hw::rtl_units()) {
    if (module == u.name) return u;
  }
  throw InputError("--units: no RTL unit '" + name + "'");
}

// Area and clock of the units asked for; the design's totals once the PE and the shared units
// are among them.
UnitRequest unit_request(const std::string& name, const EstimateRequest& r,
                         const tlm_model::DesignPoint& d) {
  const hw::RtlUnit& unit = rtl_unit(name);
  UnitRequest q;
  q.top = unit.name;
  q.sources = unit.sources;
  q.parameters = unit_parameters(name, d);
  // The PE's ring position (pe.sv's id, strapped by pe_array) as PE 0's.
  if (name == "pe") q.strapped = {{"id", "8'd0"}};
  q.formats = r.formats;
  q.clock_mhz = d.clock_mhz;
  return q;
}

void add_area_and_clock(const EstimateRequest& r, const tlm_model::DesignPoint& d, json& report,
                        const json& frame) {
  std::vector<std::string> units = r.units;
  bool price_memories = false;
  if (std::find(units.begin(), units.end(), "all") != units.end()) {
    units = all_units();
    price_memories = true;
  }
  // "memories": the RTL's memories priced without synthesising any logic.
  const auto memories_at = std::find(units.begin(), units.end(), "memories");
  if (memories_at != units.end()) {
    units.erase(memories_at);
    price_memories = true;
  }
  if (units.empty() && !price_memories) return;
  // The PE's area comes with the array's memories: the design's totals need both.
  if (std::find(units.begin(), units.end(), "pe") != units.end()) price_memories = true;
  json area = {{"kernels", json::object()}, {"units", json::object()}};
  std::map<std::string, UnitResult> results;
  int n = 0;
  for (const std::string& name : units) {
    if (r.progress) r.progress("synthesis", n++, static_cast<int>(units.size()));
    results[name] = synthesise(unit_request(name, r, d), r.synthesis);
    const bool kernel = std::find(kKernels.begin(), kKernels.end(), name) != kKernels.end();
    area[kernel ? "kernels" : "units"][name] = unit_json(results[name]);
  }
  double kernels_logic = 0;
  for (const auto& [name, k] : area["kernels"].items())
    kernels_logic += k["logic_um2"].get<double>();
  area["kernels_logic_um2"] = kernels_logic;
  // The RTL's memories as Yosys infers them, priced by port, over every unit of the array; the
  // capacities' bits at one single-port density beside them.
  double port_aware = 0;
  if (price_memories) {
    const SramModel macros =
        read_sram_model(r.sram_model.empty() ? default_sram_model_path() : r.sram_model);
    json rtl_memories = json::array();
    std::map<std::string, long long> rtl_bits;  // by the model's structure
    long long rtl_total_bits = 0;
    for (const auto& [unit, instances] : array_units(d.pes)) {
      for (const RtlMemory& m : memory_inventory(unit_request(unit, r, d), r.synthesis)) {
        const PricedMemory priced = price(macros, m);
        port_aware += static_cast<double>(instances) * priced.um2;
        rtl_total_bits += instances * m.bits();
        const std::string structure = structure_of(m.name);
        rtl_bits[structure.empty() ? "(not in the capacities)" : structure] += instances * m.bits();
        rtl_memories.push_back({{"unit", unit},
                                {"instance", m.name},
                                {"instances", instances},
                                {"words", m.words},
                                {"width", m.width},
                                {"read_ports", m.read_ports},
                                {"write_ports", m.write_ports},
                                {"bits", m.bits()},
                                {"macro", priced.kind->name},
                                {"um2_each", priced.um2},
                                {"structure", structure}});
      }
    }
    area["memories"] = rtl_memories;
    area["sram_model"] = macros.source;
    area["sram_bits_rtl"] = rtl_total_bits;
    json by_structure = json::object();
    for (const auto& [structure, bits] : rtl_bits) {
      by_structure[structure] = {{"rtl_bits", bits}};
      if (report["memory"].contains(structure)) {
        by_structure[structure]["capacity_bits"] = report["memory"][structure]["bits_total"];
      }
    }
    area["rtl_memory_by_structure"] = by_structure;
    area["sram_um2"] = port_aware;
  } else {
    area["sram_um2"] = nullptr;
  }
  area["sram_um2_capacities_single_port"] = sram_um2(report["memory"], r.sram_um2_per_bit);
  area["sram_um2_per_bit"] = r.sram_um2_per_bit;
  area["sram_density_source"] = r.sram_density_source;
  area["liberty"] = r.synthesis.liberty;
  area["estimate"] =
      "logic: the RTL mapped by Yosys onto the liberty's cells; SRAM: each RTL memory (Yosys' "
      "$mem cells) priced by its ports with the macro model, an estimate";
  // The array's units besides the PE: the shared ones, and the combine unit (also a kernel).
  const auto units_of_array = array_units(d.pes);
  const bool whole =
      price_memories && std::all_of(units_of_array.begin(), units_of_array.end(),
                                    [&](const auto& u) { return results.count(u.first) != 0; });
  if (whole) {
    double per_pe = 0;
    for (const auto& [unit, n] : kPerPe) per_pe += n * results[unit].logic_um2;
    double logic = d.pes * per_pe;
    for (const std::string& unit : kOnce) logic += results[unit].logic_um2;
    area["logic_um2"] = logic;
    area["sram_um2"] = port_aware;
    area["total_um2"] = logic + port_aware;
    area["per_pe_logic_um2"] = per_pe;
  } else {
    area["logic_um2"] = nullptr;
    area["total_um2"] = nullptr;
    area["partial"] =
        "the design's totals need memories, pe, link_port, gradient_link_port, distributor and "
        "combine_unit";
  }
  report["area"] = area;
  if (results.empty()) return;

  // The clock: the slowest unit synthesised sets fmax.
  std::string slowest;
  for (const auto& [name, u] : results) {
    if (slowest.empty() || u.fmax_mhz < results[slowest].fmax_mhz) slowest = name;
  }
  const UnitResult& s = results[slowest];
  // Register to register alone: what the logic between flip-flops allows, ports aside.
  std::string slow_registers;
  for (const auto& [name, u] : results) {
    if (u.register_fmax_mhz > 0 &&
        (slow_registers.empty() ||
         u.register_fmax_mhz < results[slow_registers].register_fmax_mhz)) {
      slow_registers = name;
    }
  }
  json clock = {{"requested_mhz", d.clock_mhz},
                {"fmax_mhz", s.fmax_mhz},
                {"worst_slack_ns", s.worst_slack_ns},
                {"closes", s.worst_slack_ns >= 0},
                {"critical_unit", slowest},
                {"critical_endpoint", s.critical_endpoint},
                {"critical_path_ns", s.critical_path_ns},
                {"scope",
                 "register-to-register and port paths of the mapped logic, an SRAM macro's "
                 "pins timed as constraints/sram_timing.lib (or --sram-timing) models them"}};
  if (!slow_registers.empty()) {
    clock["register_fmax_mhz"] = results[slow_registers].register_fmax_mhz;
    clock["register_path_ns"] = results[slow_registers].register_path_ns;
    clock["register_critical_unit"] = slow_registers;
  }
  clock["critical_from"] = s.critical_from;
  clock["critical_to"] = s.critical_to;
  if (s.worst_slack_ns < 0) {
    const std::string path = "path from " + s.critical_from + " to " + s.critical_to;
    char advice[640];
    std::snprintf(advice, sizeof advice,
                  "%.0f MHz does not close: %s's %s takes %.2f ns against a %.2f ns period. "
                  "Split that path over %d pipeline stages (area.*.worst_paths lists the next "
                  "ones), or give a faster library with --liberty FILE.",
                  d.clock_mhz, slowest.c_str(), path.c_str(), s.critical_path_ns, d.period_ns(),
                  static_cast<int>(std::ceil(s.critical_path_ns / d.period_ns())));
    clock["to_close"] = advice;
  }
  if (!frame.is_null()) {
    const double cycles = frame["cycles"].get<double>();
    clock["fps_at_fmax"] = s.fmax_mhz * 1e6 / cycles;
    if (r.target_fps > 0) clock["min_pes_for_target"] = min_pes(r, s.fmax_mhz, d.pes, cycles);
  }
  report["clock"] = clock;
}

}  // namespace

const std::vector<std::string>& all_units() {
  static const std::vector<std::string> units = [] {
    std::vector<std::string> u = kKernels;
    u.insert(u.end(), kShared.begin(), kShared.end());
    return u;
  }();
  return units;
}

void check_request(const EstimateRequest& r) {
  for (const int n : r.volume) {
    if (n < 16 || n > 4096) {
      throw InputError("--volume-size: each axis must be in [16, 4096], not " + std::to_string(n));
    }
  }
  if (r.params.pes < 1 || r.params.pes > 32) throw InputError("--pes must be in [1, 32]");
  if (!(r.params.clock_mhz > 0)) throw InputError("--clock-mhz must be above 0");
  if (!(r.target_fps >= 0)) throw InputError("--fps must be 0 (none) or more");
}

json design_of(const EstimateRequest& r) {
  json design = tlm_model::design_json(tlm_model::make_design_point(r.params, r.formats, r.volume));
  design["target_fps"] = r.target_fps;
  design["view"] = r.view == ViewKind::kPaper       ? "paper"
                   : r.view == ViewKind::kWorstCase ? "worst-case"
                                                    : "explicit";
  return design;
}

json run_estimate(const EstimateRequest& request) {
  check_request(request);
  // --sections auto: the fewest strips that fit the SRAM budget, fixed before any model runs.
  EstimateRequest r = request;
  tlm_model::DesignPoint d = tlm_model::make_design_point(r.params, r.formats, r.volume);
  tlm_model::resolve_sections(d);
  r.params.sections = d.sections;
  json report;
  report["design"] = design_of(r);
  const long long voxels = static_cast<long long>(r.volume[0]) * r.volume[1] * r.volume[2];
  json frame;
  if (voxels <= kMaxSimulatedVoxels) {
    json sim = simulate(r, synthetic_scene(r.volume), "model");
    for (const char* key : {"frame", "dram", "links", "memory", "plan", "pes"}) {
      report[key] = sim[key];
    }
    frame = report["frame"];
    report["frame"].erase("slice_end_cycles");
    // Channels of this DRAM that the target rate needs (at least one).
    const double bytes = report["dram"]["bytes_per_frame"].get<double>();
    const double fps = r.target_fps > 0 ? r.target_fps : frame["fps"].get<double>();
    const double per_channel = d.dram.bytes_per_second() / d.dram.channels;
    report["dram"]["channels_needed"] =
        std::max(1, static_cast<int>(std::ceil(bytes * fps / per_channel)));
    report["dram"]["gbytes_per_s_needed"] = bytes * fps / 1e9;
    if (r.check_sim) {
      const json check = simulate(r, checker_scene(r.volume), "check-sim");
      const long long a = frame["cycles"], b = check["frame"]["cycles"];
      report["check_sim"] = {{"source", "checker phantom"},
                             {"cycles", b},
                             {"estimate_cycles", a},
                             {"difference", b == 0 ? 0.0 : static_cast<double>(a - b) / b}};
    }
  } else {
    // Beyond what the model holds: the capacities only.
    json memory;
    for (const auto& [name, c] : tlm_model::capacities(d)) {
      memory[name] = {
          {"instances", c.instances}, {"bits_each", c.bits_each}, {"bits_total", c.bits_total()}};
    }
    report["memory"] = memory;
    report["frame"] = nullptr;
    report["not_simulated"] =
        "the structural model holds at most 2^30 voxels; memory, area and "
        "clock are given, cycles and traffic are not";
  }
  long long bits = 0;
  for (const auto& [name, m] : report["memory"].items()) bits += m["bits_total"].get<long long>();
  report["memory_bits_total"] = bits;
  add_area_and_clock(r, d, report, frame);
  return report;
}

}  // namespace erp::estimate
