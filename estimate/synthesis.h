#pragma once
// Logic area and timing of one RTL unit in a standard-cell library: Yosys maps the unit
// (memories kept as $mem cells, i.e. SRAM macros costed apart, and timed by their pins'
// model in constraints/sram_timing.lib), OpenSTA times the netlist against
// constraints/estimate.sdc. Results are cached under a content hash of the flow, the
// sources, the formats, the parameters and the liberty file, so a repeated estimate reads them
// back in milliseconds.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "erp/formats.h"

namespace erp::estimate {

struct SynthesisSetup {
  std::string liberty;      // a .lib file
  std::string sdc;          // the SDC template (constraints/estimate.sdc)
  std::string abc_script;   // constraints/yosys/abc_map.abc
  std::string sram_timing;  // the SRAM macros' pin timing (constraints/sram_timing.lib)
  std::string sram_map;     // constraints/yosys/sram_timing_map.v
  std::string cache_dir;    // created when missing
  std::function<void(const std::string& line)> progress;  // one line per first synthesis
};

struct UnitRequest {
  std::string top;
  std::vector<std::string> sources;             // submodules first, then the unit
  std::map<std::string, long long> parameters;  // chparam on the top
  // Input ports of the top tied to a constant (a Verilog constant, e.g. 8'd0), as an instance
  // straps them: Yosys propagates the constant into the logic, as it would a parameter's.
  std::map<std::string, std::string> strapped;
  hw::Formats formats = hw::kDefaultFormats;
  double clock_mhz = 200;
};

// A register-to-register path, by the registers' RTL names (a memory's pins as the memory).
struct TimingPath {
  std::string from, to;
  double ns = 0;
  int cells = 0;  // logic between the two
};

struct UnitResult {
  long long cells = 0, flip_flops = 0, memories = 0;  // memories: $mem cells left as macros
  double logic_um2 = 0;
  // Every constrained path (ports included), and register to register alone (0: no registers).
  double worst_slack_ns = 0, critical_path_ns = 0, fmax_mhz = 0;
  double register_path_ns = 0, register_fmax_mhz = 0;
  std::string critical_endpoint;           // the netlist's pin
  std::string critical_from, critical_to;  // the worst path's ends: registers, SRAMs or ports
  // The slowest register-to-register paths, one per pair of registers (bits aside), slowest
  // first: where pipelining would raise fmax.
  std::vector<TimingPath> worst_paths;
  bool cached = false;           // the synthesis came from the cache
  double synthesis_seconds = 0;  // of the run that made it
};

// One memory as the RTL declares it, from Yosys' $mem_v2 cell after `memory -nomap`: the
// instance path (its MEMID), words, width and ports.
struct RtlMemory {
  std::string name;
  long long words = 0, width = 0;
  int read_ports = 0, write_ports = 0;
  long long bits() const { return words * width; }
};

// The $mem_v2 cells of a Yosys `dump` (RTLIL), in order.
std::vector<RtlMemory> parse_memory_dump(const std::string& rtlil);

// Every memory of a unit as the RTL declares it: the front of the synthesis flow (elaborate,
// flatten, infer memories) alone, cached like a synthesis. Seconds even for a PE at 512^3.
std::vector<RtlMemory> memory_inventory(const UnitRequest& request, const SynthesisSetup& setup);

// True if `tool` (a name, or a path) is an executable file, looked up on the PATH.
bool on_path(const std::string& tool);

// Throws InputError if a tool is missing or fails (its log's path in the message).
UnitResult synthesise(const UnitRequest& request, const SynthesisSetup& setup);

// The SystemVerilog package of `formats`, as cmake/GenerateFormats.cmake writes it.
std::string formats_package(const hw::Formats& formats);

// The default cache folder: $ERP_CACHE_DIR, else $XDG_CACHE_HOME/erp, else ~/.cache/erp.
std::string default_cache_dir();

// The flow's files from the source tree's constraints/, osu018 (Debian qflow-tech-osu018) as the
// library and default_cache_dir(); no progress callback.
SynthesisSetup default_setup();

}  // namespace erp::estimate
