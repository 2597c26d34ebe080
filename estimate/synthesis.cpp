#include "estimate/synthesis.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "estimate/cache_lock.h"
#include "host/golden_frame.h"
#include "reference/error.h"

namespace erp::estimate {
namespace fs = std::filesystem;
namespace {

// The register-to-register paths a unit's report lists.
constexpr std::size_t kWorstPaths = 8;

// Bumped whenever the flow below changes what it produces, so old cache entries go unused.
constexpr const char* kFlowVersion = "erp-estimate-flow-3";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw InputError("cannot write '" + path.string() + "'");
}

std::string hex(std::uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
  return text;
}

std::uint64_t hash_text(const std::string& text, std::uint64_t seed) {
  return host::fnv1a(text.data(), text.size(), seed);
}

// Runs a tool with its output in `log`; false if it could not start or failed.
bool run_tool(const std::vector<std::string>& argv, const fs::path& log) {
  const pid_t pid = fork();
  if (pid < 0) return false;
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    std::fprintf(stderr, "cannot start %s\n", args[0]);
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
  }
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace

bool on_path(const std::string& tool) {
  if (tool.find('/') != std::string::npos) return access(tool.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (!dir.empty() && access((fs::path(dir) / tool).c_str(), X_OK) == 0) return true;
  }
  return false;
}

namespace {

void require_tool(const std::string& tool, const std::string& package) {
  if (!on_path(tool)) {
    throw InputError("erp estimate needs '" + tool + "' (Debian package " + package +
                     "; scripts/setup.sh installs it)");
  }
}

// The Yosys flow: generic mapping as the kernels' netlists are made
// (constraints/yosys/synth_memories.ys.in), then flip-flops and gates onto the library's cells,
// ABC buffering and sizing them (constraints/yosys/abc_map.abc).
// `stat` is taken with the memories still in as $mem cells (costed apart); the timing
// netlist has each memory's pins as the SRAM timing cells instead
// (constraints/yosys/sram_timing_map.v), so paths into and out of a macro are timed.
// The flow's front, up to the memories inferred and left as $mem cells.
std::string front_script(const UnitRequest& r, const std::string& package) {
  std::ostringstream s;
  s << "read_verilog -sv " << package;
  for (const std::string& f : r.sources) s << ' ' << f;
  s << "\n";
  if (!r.parameters.empty()) {
    s << "chparam";
    for (const auto& [name, value] : r.parameters) s << " -set " << name << ' ' << value;
    s << ' ' << r.top << "\n";
  }
  s << "hierarchy -top " << r.top << "\nproc\n";
  if (!r.strapped.empty()) {  // on the top, whatever name chparam gave it
    s << "select A:top\n";
    for (const auto& [port, value] : r.strapped)
      s << "connect -set " << port << ' ' << value << "\n";
    s << "select -clear\n";
  }
  s << "flatten\nopt_expr\nopt_clean\nwreduce\nalumacc\nmemory -nomap\nopt -fast\n";
  return s.str();
}

std::string yosys_script(const UnitRequest& r, const std::string& package,
                         const std::string& liberty, const std::string& abc_script,
                         const std::string& sram_timing, const std::string& sram_map) {
  std::ostringstream s;
  s << front_script(r, package) << "techmap\nopt_clean\n"
    << "dfflibmap -liberty " << liberty << "\n"
    << "abc -script " << abc_script << " -liberty " << liberty << "\n"
    << "opt_clean\n"
    << "tee -q -o stat.txt stat -liberty " << liberty << "\n"
    << "read_liberty -lib " << sram_timing << "\n";
  // A memory's initial contents are a SIZE x WIDTH parameter, which the timing cells do not
  // need and which Yosys cannot elaborate past 2^24 bits (one of the PE's memories at 256^3,
  // P = 1, holds 2^24.3).
  s << "setparam -set INIT 1'x t:$mem_v2\n"
    << "techmap -map " << sram_map << " t:$mem_v2\n"
    << "write_verilog -noattr -noexpr timing.v\n";
  return s.str();
}

// The reports are read line by line, word by word (std::regex trips GCC 12's
// maybe-uninitialized warning under the sanitizers' -O2).
std::vector<std::string> words_of(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

bool is_number(const std::string& text, double& value) {
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size();
}

void parse_stat(const std::string& stat, UnitResult& r) {
  r.cells = -1;
  std::istringstream lines(stat);
  for (std::string line; std::getline(lines, line);) {
    const std::vector<std::string> w = words_of(line);
    double v = 0;
    if (line.find("Number of cells:") != std::string::npos && is_number(w.back(), v)) {
      r.cells = static_cast<long long>(v);
    } else if (line.find("Chip area for module") != std::string::npos && is_number(w.back(), v)) {
      r.logic_um2 = v;
    } else if (w.size() == 2 && is_number(w[1], v)) {
      // A cell line, "NAME COUNT": flip-flops are the library's DFF and latch cells.
      const long long n = static_cast<long long>(v);
      if (w[0].rfind("$mem", 0) == 0) {
        r.memories += n;
      } else if (w[0].find("DFF") != std::string::npos || w[0].find("LAT") != std::string::npos) {
        r.flip_flops += n;
      }
    }
  }
}

std::string sdc_text(const std::string& sdc_template, double clock_mhz) {
  char header[160];
  std::snprintf(header, sizeof header, "set clock_port ap_clk\nset period_ns %.6f\n",
                1e3 / clock_mhz);
  return header + sdc_template;
}

// What OpenSTA reports once the design and the SDC are in: the worst path of all, the worst
// register to register (absent in a unit without registers), the worst negative slack. Then
// "erp_worst FROM TO" for the worst path of all, and one "erp_path FROM TO NS CELLS" line per
// register endpoint, slowest first. A register is named by the net its Q drives (the RTL
// register's name, a bit of it), an SRAM timing cell by its own name, a port by its name.
constexpr const char* kTimingScript = R"(report_checks -path_delay max -digits 3 -format end
report_checks -from [all_registers -clock_pins] -to [all_registers -data_pins] -path_delay max -digits 3 -format end
report_wns -digits 3
proc erp_register {pin} {
  set cell [get_full_name [get_cells -of_objects $pin]]
  set q [get_pins -quiet $cell/Q]
  if {$q == ""} { return $cell }
  return [get_full_name [get_nets -of_objects $q]]
}
proc erp_ends {pins} {
  set first [lindex $pins end]
  if {[get_full_name $first] == $::clock_port} {
    set from [erp_register [lindex $pins end-1]]
  } else {
    set from [get_full_name $first]
  }
  set last [lindex $pins 0]
  if {[$last is_top_level_port]} { set to [get_full_name $last] } else { set to [erp_register $last] }
  return "$from $to"
}
foreach end [find_timing_paths -path_delay max -group_count 1 -endpoint_count 1] {
  puts "erp_worst [erp_ends [[$end path] pins]]"
}
foreach end [find_timing_paths -from [all_registers -clock_pins] -to [all_registers -data_pins] -path_delay max -group_count 4000 -endpoint_count 1 -sort_by_slack] {
  set pins [[$end path] pins]
  puts "erp_path [erp_ends $pins] [format %.3f [expr {[$end data_arrival_time] * 1e9}]] [expr {([llength $pins] - 4) / 2}]"
}
)";

// An SRAM timing cell's name (constraints/yosys/sram_timing_map.v) as its memory's:
// "bank.write_port[0].data[3].pin" -> "bank (SRAM)".
std::string memory_of(const std::string& name) {
  for (const char* port : {".write_port[", ".read_port["}) {
    const std::size_t at = name.find(port);
    if (at != std::string::npos) return name.substr(0, at) + " (SRAM)";
  }
  return name;
}

// A register's name without its bit: "a.b[3]" -> "a.b".
std::string register_of(const std::string& bit) {
  const std::string name = memory_of(bit);
  if (name.empty() || name.back() != ']') return name;
  const std::size_t open = name.rfind('[');
  return open == std::string::npos ? name : name.substr(0, open);
}

// OpenSTA's "report_checks -format end" lines: every path, then register to register only
// (absent in a unit without registers), and report_wns; then the erp_path lines.
void parse_timing(const std::string& log, double period_ns, UnitResult& r) {
  // An end line: "ENDPOINT (CELL or direction) REQUIRED ACTUAL SLACK (MET|VIOLATED)".
  struct End {
    std::string endpoint;
    double actual, slack;
  };
  std::vector<End> ends;
  bool have_wns = false;
  double wns = 0;
  std::istringstream lines(log);
  for (std::string line; std::getline(lines, line);) {
    const std::vector<std::string> w = words_of(line);
    double required = 0, actual = 0, slack = 0;
    if (w.size() == 3 && w[0] == "erp_worst") {
      r.critical_from = register_of(w[1]);
      r.critical_to = register_of(w[2]);
    } else if (w.size() == 5 && w[0] == "erp_path" && is_number(w[3], actual) &&
               is_number(w[4], required)) {
      TimingPath path{register_of(w[1]), register_of(w[2]), actual, static_cast<int>(required)};
      const bool seen = std::any_of(r.worst_paths.begin(), r.worst_paths.end(), [&](auto& q) {
        return q.from == path.from && q.to == path.to;
      });
      if (!seen && r.worst_paths.size() < kWorstPaths) r.worst_paths.push_back(path);
    } else if (w.size() >= 5 && w[1].front() == '(' && w[1].back() == ')' &&
               is_number(w[2], required) && is_number(w[3], actual) && is_number(w[4], slack)) {
      ends.push_back({w[0], actual, slack});
    } else if (w.size() == 2 && w[0] == "wns" && is_number(w[1], wns)) {
      have_wns = true;
    }
  }
  if (!ends.empty()) {
    r.critical_endpoint = ends[0].endpoint;
    r.critical_path_ns = ends[0].actual;
    r.worst_slack_ns = ends[0].slack;
  } else if (have_wns) {
    r.worst_slack_ns = wns;  // no constrained path
  } else {
    throw InputError("cannot read OpenSTA's report");
  }
  r.fmax_mhz = 1e3 / (period_ns - r.worst_slack_ns);
  if (ends.size() > 1) {
    r.register_path_ns = ends[1].actual;
    r.register_fmax_mhz = 1e3 / (period_ns - ends[1].slack);
  }
}

// OpenSTA's Verilog reader takes one name per net bit and no concatenations, and the top under
// its own name (chparam renames it): Yosys rewrites its netlist so, once per synthesis.
fs::path timing_netlist(const fs::path& dir, const std::string& top, const SynthesisSetup& setup) {
  const fs::path out = dir / "sta_netlist.v";
  if (fs::exists(out)) return out;
  std::ostringstream s;
  s << "read_liberty -lib " << setup.liberty << "\nread_liberty -lib " << setup.sram_timing
    << "\nread_verilog timing.v\nhierarchy -auto-top\n"
    << "rename -top " << top << "\nsplitnets -ports\nsplitnets\nopt_clean -purge\n"
    << "write_verilog -noattr -noexpr sta_netlist.partial.v\n";
  write_text(dir / "sta_netlist.ys", s.str());
  const fs::path log = dir / "sta_netlist.log";
  if (!run_tool({"sh", "-c", "cd '" + dir.string() + "' && exec yosys -q -s sta_netlist.ys"},
                log)) {
    throw InputError("Yosys failed to write " + top + "'s timing netlist: see " + log.string());
  }
  fs::rename(dir / "sta_netlist.partial.v", out);
  return out;
}

}  // namespace

std::vector<RtlMemory> parse_memory_dump(const std::string& rtlil) {
  std::vector<RtlMemory> out;
  std::istringstream lines(rtlil);
  bool in_cell = false;
  for (std::string line; std::getline(lines, line);) {
    const std::vector<std::string> w = words_of(line);
    if (w.size() >= 3 && w[0] == "cell" && w[1] == "$mem_v2") {
      in_cell = true;
      out.emplace_back();
      out.back().name = w[2];
    } else if (in_cell && w.size() == 1 && w[0] == "end") {
      in_cell = false;
    } else if (in_cell && w.size() >= 3 && w[0] == "parameter") {
      RtlMemory& m = out.back();
      double v = 0;
      const bool number = is_number(w[2], v);
      if (w[1] == "\\MEMID") {
        // "\\name": the RTL's path of the memory, without RTLIL's escapes.
        std::string id = w[2];
        id.erase(std::remove(id.begin(), id.end(), '"'), id.end());
        while (!id.empty() && id.front() == '\\') id.erase(id.begin());
        m.name = id;
      } else if (w[1] == "\\SIZE" && number) {
        m.words = static_cast<long long>(v);
      } else if (w[1] == "\\WIDTH" && number) {
        m.width = static_cast<long long>(v);
      } else if (w[1] == "\\RD_PORTS" && number) {
        m.read_ports = static_cast<int>(v);
      } else if (w[1] == "\\WR_PORTS" && number) {
        m.write_ports = static_cast<int>(v);
      }
    }
  }
  return out;
}

std::vector<RtlMemory> memory_inventory(const UnitRequest& request, const SynthesisSetup& setup) {
  const std::string package = formats_package(request.formats);
  // A memory's initial contents are a SIZE x WIDTH parameter: dropped before the dump prints it.
  const std::string tail =
      "setparam -set INIT 1'x t:$mem_v2\ntee -q -o memories.il dump t:$mem_v2\n";
  std::uint64_t key = hash_text(kFlowVersion, 1469598103934665603ull);
  key = hash_text(front_script(request, "pkg") + tail, key);
  key = hash_text(package, key);
  for (const std::string& f : request.sources) key = hash_text(read_text(f), key);
  const fs::path dir = fs::absolute(setup.cache_dir).lexically_normal() / "memories" /
                       (request.top + "-" + hex(key));
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError("cannot create the cache folder '" + dir.string() + "'");
  const CacheLock lock(dir.string(), 3600.0, [] {});
  const fs::path dump = dir / "memories.il";
  if (!fs::exists(dump)) {
    require_tool("yosys", "yosys");
    write_text(dir / "erp_formats_pkg.sv", package);
    write_text(dir / "memories.ys",
               front_script(request, (dir / "erp_formats_pkg.sv").string()) + tail);
    const fs::path log = dir / "yosys.log";
    if (!run_tool({"sh", "-c", "cd '" + dir.string() + "' && exec yosys -q -s memories.ys"}, log) ||
        !fs::exists(dump)) {
      throw InputError("Yosys failed to list " + request.top + "'s memories: see " + log.string());
    }
  }
  return parse_memory_dump(read_text(dump.string()));
}

std::string formats_package(const hw::Formats& formats) {
  std::ostringstream s;
  s << "// Written by erp estimate from its formats.\npackage erp_formats_pkg;\n";
  for (const hw::FormatField& field : hw::kFormatFields) {
    std::string upper = field.name;
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    s << "  localparam int " << upper << " = " << formats.*field.member << ";\n";
  }
  s << "endpackage\n";
  return s.str();
}

std::string default_cache_dir() {
  if (const char* dir = std::getenv("ERP_CACHE_DIR"); dir && *dir) return dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) {
    return (fs::path(xdg) / "erp").string();
  }
  const char* home = std::getenv("HOME");
  return (fs::path(home && *home ? home : "/tmp") / ".cache" / "erp").string();
}

SynthesisSetup default_setup() {
  SynthesisSetup s;
  s.liberty = ERP_DEFAULT_LIBERTY;
  s.sdc = ERP_CONSTRAINTS_DIR "/estimate.sdc";
  s.abc_script = ERP_CONSTRAINTS_DIR "/yosys/abc_map.abc";
  s.sram_timing = ERP_CONSTRAINTS_DIR "/sram_timing.lib";
  s.sram_map = ERP_CONSTRAINTS_DIR "/yosys/sram_timing_map.v";
  s.cache_dir = default_cache_dir();
  return s;
}

UnitResult synthesise(const UnitRequest& request, const SynthesisSetup& setup) {
  const std::string package = formats_package(request.formats);
  const std::string liberty_text = read_text(setup.liberty);
  // The key covers everything the netlist depends on; the liberty by content, not by path.
  std::uint64_t key = hash_text(kFlowVersion, 1469598103934665603ull);
  key = hash_text(yosys_script(request, "pkg", "lib", "abc", "sram", "map"), key);
  key = hash_text(read_text(setup.abc_script), key);
  key = hash_text(read_text(setup.sram_map), key);
  key = hash_text(package, key);
  for (const std::string& f : request.sources) key = hash_text(read_text(f), key);
  key = hash_text(liberty_text, key);
  // Absolute: Yosys runs inside the entry, and reads the files named in its script from there.
  const fs::path dir = fs::absolute(setup.cache_dir).lexically_normal() / "synthesis" /
                       (request.top + "-" + hex(key));
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError("cannot create the cache folder '" + dir.string() + "'");
  // Another process (a parallel sweep point) may be making this entry: wait for it, then read
  // what it wrote. A PE at 512^3 synthesises for hours, hence the long bound.
  const CacheLock lock(dir.string(), 12 * 3600.0, [&] {
    if (setup.progress) {
      setup.progress("waiting for another process's synthesis of " + request.top + " (" +
                     dir.string() + ")");
    }
  });

  UnitResult result;
  const fs::path stat_path = dir / "stat.txt", netlist = dir / "timing.v";
  const fs::path done = dir / "synthesis.json";
  if (fs::exists(done) && fs::exists(stat_path) && fs::exists(netlist)) {
    result.cached = true;
    result.synthesis_seconds =
        nlohmann::json::parse(read_text(done.string())).value("seconds", 0.0);
  } else {
    require_tool("yosys", "yosys");
    if (setup.progress) {
      // A PE takes tens of minutes the first time: say so, and how to skip it.
      setup.progress("synthesising " + request.top + " with " +
                     fs::path(setup.liberty).filename().string() +
                     " (once: cached for next time; --units none skips area and clock)");
    }
    write_text(dir / "erp_formats_pkg.sv", package);
    write_text(dir / "synth.ys",
               yosys_script(request, (dir / "erp_formats_pkg.sv").string(), setup.liberty,
                            setup.abc_script, setup.sram_timing, setup.sram_map));
    const auto start = std::chrono::steady_clock::now();
    const fs::path log = dir / "yosys.log";
    // Yosys writes stat.txt and timing.v into its working folder.
    const bool ok =
        run_tool({"sh", "-c", "cd '" + dir.string() + "' && exec yosys -q -s synth.ys"}, log);
    if (!ok || !fs::exists(stat_path) || !fs::exists(netlist)) {
      throw InputError("Yosys failed on " + request.top + ": see " + log.string());
    }
    result.synthesis_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // Last, and whole: its presence says the entry is complete.
    const fs::path done_partial = dir / "synthesis.json.partial";
    write_text(done_partial, nlohmann::json{{"seconds", result.synthesis_seconds}}.dump() + "\n");
    fs::rename(done_partial, done);
  }
  parse_stat(read_text(stat_path.string()), result);
  if (result.cells < 0) throw InputError("cannot read Yosys' statistics in " + stat_path.string());

  // Timing, per clock: cheap next to the synthesis, cached beside it all the same.
  const fs::path sta_netlist = timing_netlist(dir, request.top, setup);
  const double period_ns = 1e3 / request.clock_mhz;
  const std::string sdc = sdc_text(read_text(setup.sdc), request.clock_mhz);
  // The SRAM model only times the netlist: a new one reruns OpenSTA, not Yosys.
  const std::string timing_key =
      hex(hash_text(read_text(setup.sram_timing), hash_text(kTimingScript, hash_text(sdc, key))));
  const fs::path sta_log = dir / ("sta-" + timing_key + ".log");
  if (!fs::exists(sta_log)) {
    require_tool("sta", "opensta");
    const fs::path sdc_path = dir / ("sta-" + timing_key + ".sdc");
    const fs::path tcl_path = dir / ("sta-" + timing_key + ".tcl");
    write_text(sdc_path, sdc);
    std::ostringstream tcl;
    tcl << "read_liberty " << setup.liberty << "\nread_liberty " << setup.sram_timing
        << "\nread_verilog " << sta_netlist.string() << "\nlink_design " << request.top
        << "\nsource " << sdc_path.string() << "\n"
        << kTimingScript;
    write_text(tcl_path, tcl.str());
    const fs::path partial = dir / ("sta-" + timing_key + ".partial");
    if (!run_tool({"sta", "-no_splash", "-exit", tcl_path.string()}, partial) ||
        read_text(partial.string()).find("Error:") != std::string::npos) {
      throw InputError("OpenSTA failed on " + request.top + ": see " + partial.string());
    }
    UnitResult check;
    parse_timing(read_text(partial.string()), period_ns, check);  // throws on a bad report
    fs::rename(partial, sta_log);
  }
  parse_timing(read_text(sta_log.string()), period_ns, result);
  return result;
}

}  // namespace erp::estimate
