#include "app/estimate_page.h"

#include <algorithm>
#include <map>
#include <sstream>
#include <vector>

#include "app/html_parts.h"

namespace erp::app {
namespace {

using nlohmann::json;

std::string volume_text(const json& d) {
  const int x = d["volume"][0], y = d["volume"][1], z = d["volume"][2];
  if (x == y && y == z) return std::to_string(x) + "^3";
  return std::to_string(x) + "x" + std::to_string(y) + "x" + std::to_string(z);
}

std::string or_dash(const json& v, double scale, int digits) {
  return v.is_number() ? fixed(v.get<double>() * scale, digits) : "&mdash;";
}

const json& at(const json& r, const char* pointer) {
  static const json missing;
  const json::json_pointer p(pointer);
  return r.contains(p) ? r.at(p) : missing;
}

// Each unit synthesised, slowest first, with its slowest register-to-register paths: where
// pipelining would raise the clock.
std::string clock_table(const json& area) {
  std::vector<std::pair<double, std::string>> order;
  std::map<std::string, const json*> units;
  for (const char* group : {"kernels", "units"}) {
    if (!area.contains(group)) continue;
    for (const auto& [name, u] : area[group].items()) {
      order.emplace_back(u["fmax_mhz"].get<double>(), name);
      units[name] = &u;
    }
  }
  if (order.empty()) return "";
  std::sort(order.begin(), order.end());
  std::ostringstream h;
  h << "<h2>Where the clock goes</h2>\n<table><tr><th>unit</th><th>fmax (MHz)</th><th>register "
       "to register (MHz)</th><th style=\"text-align:left\">slowest register paths (ns, "
       "cells)</th></tr>\n";
  for (const auto& [fmax, name] : order) {
    const json& u = *units[name];
    h << "<tr><td style=\"text-align:left\">" << name << "</td><td>" << fixed(fmax, 0)
      << "</td><td>" << or_dash(u["register_fmax_mhz"], 1, 0)
      << "</td><td style=\"text-align:left\">";
    int shown = 0;
    for (const json& p : u.value("worst_paths", json::array())) {
      if (shown++ == 3) break;
      h << (shown > 1 ? "<br>" : "") << p["from"].get<std::string>() << " &rarr; "
        << p["to"].get<std::string>() << " (" << fixed(p["ns"].get<double>(), 2) << ", "
        << p["cells"].get<int>() << ")";
    }
    h << "</td></tr>\n";
  }
  h << "</table>\n";
  return h.str();
}

}  // namespace

std::string estimate_page(const std::vector<json>& points, const json& plots) {
  const json& r = points.front();
  const json& d = r["design"];
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>erp estimate: "
    << volume_text(d) << ", " << d["pes"].get<int>() << " PEs</title>" << kPageStyle
    << "</head><body>\n";
  h << "<h1>erp estimate: " << volume_text(d) << " at " << d["pes"].get<int>() << " PEs, "
    << fixed(d["clock_mhz"].get<double>(), 0) << " MHz</h1>\n";
  h << "<p class=\"note\">Cycles, DRAM and link traffic come from the structural model run on the "
       "view ("
    << d["view"].get<std::string>()
    << "); on-chip memory from the design point's capacities; logic area and clock from the RTL "
       "mapped by Yosys onto "
    << (r.contains("area") ? r["area"]["liberty"].get<std::string>() : std::string("no library"))
    << " and timed by OpenSTA; SRAM area is memory bits times a macro density (an "
       "estimate). The data: <a href=\"estimate.json\">estimate.json</a>, <a "
       "href=\"estimate.csv\">estimate.csv</a>.</p>\n";

  h << "<h2>The design point</h2>\n<table><tr><th>figure</th><th>value</th></tr>\n";
  const auto row = [&](const std::string& name, const std::string& value) {
    h << "<tr><td style=\"text-align:left\">" << name << "</td><td>" << value << "</td></tr>\n";
  };
  row("cycles per frame", or_dash(at(r, "/frame/cycles"), 1, 0));
  row("frames/s at the clock", or_dash(at(r, "/frame/fps"), 1, 1));
  row("bound",
      at(r, "/frame/bound").is_string() ? at(r, "/frame/bound").get<std::string>() : "&mdash;");
  row("on-chip memory (Mbit)", fixed(r["memory_bits_total"].get<double>() / 1e6, 1));
  row("DRAM bytes per frame (MB)", or_dash(at(r, "/dram/bytes_per_frame"), 1e-6, 2));
  row("DRAM GB/s at " + fixed(d["target_fps"].get<double>(), 0) + " frames/s",
      or_dash(at(r, "/dram/gbytes_per_s_needed"), 1, 2));
  row("DRAM channels needed (" + d["dram"]["type"].get<std::string>() + ")",
      or_dash(at(r, "/dram/channels_needed"), 1, 0));
  row("busiest link, words a cycle", or_dash(at(r, "/links/max_words_per_cycle"), 1, 2));
  row("logic area (mm^2)", or_dash(at(r, "/area/logic_um2"), 1e-6, 2));
  row("SRAM area (mm^2, estimate)", or_dash(at(r, "/area/sram_um2"), 1e-6, 2));
  row("total area (mm^2)", or_dash(at(r, "/area/total_um2"), 1e-6, 2));
  row("fmax (MHz)", or_dash(at(r, "/clock/fmax_mhz"), 1, 0));
  if (at(r, "/clock/closes").is_boolean()) {
    row("the clock closes", at(r, "/clock/closes").get<bool>() ? "yes" : "no");
  }
  row("smallest P for the target at fmax", or_dash(at(r, "/clock/min_pes_for_target"), 1, 0));
  h << "</table>\n";
  if (at(r, "/clock/to_close").is_string()) {
    h << "<p>" << at(r, "/clock/to_close").get<std::string>() << "</p>\n";
  }
  if (at(r, "/area").is_object()) h << clock_table(r["area"]);

  h << "<h2>On-chip memory</h2>\n<table><tr><th>structure</th><th>instances</th><th>bits "
       "each</th><th>Mbit total</th><th>high-water mark (bits)</th></tr>\n";
  for (const auto& [name, m] : r["memory"].items()) {
    h << "<tr><td style=\"text-align:left\">" << name << "</td><td>" << m["instances"]
      << "</td><td>" << m["bits_each"] << "</td><td>"
      << fixed(m["bits_total"].get<double>() / 1e6, 2) << "</td><td>"
      << (m.contains("high_water_bits") ? m["high_water_bits"].dump() : "&mdash;")
      << "</td></tr>\n";
  }
  h << "</table>\n";

  // The published figures of the two 1999 systems; everything else is this design's.
  const json& fps = at(r, "/frame/fps");
  const json& samples = at(r, "/frame/samples");
  std::string rate = "&mdash;";
  if (fps.is_number() && samples.is_number()) {
    rate = fixed(fps.get<double>() * samples.get<double>() / 1e6, 0);
  }
  h << "<h2>Against VolumePro 500 and EM-Cube</h2>\n<table><tr><th></th><th>this design</th>"
       "<th>VolumePro 500</th><th>EM-Cube</th></tr>\n"
    << "<tr><td style=\"text-align:left\">projection</td><td>perspective (ER)</td>"
       "<td>parallel only</td><td>&mdash;</td></tr>\n"
    << "<tr><td style=\"text-align:left\">volume</td><td>" << volume_text(d) << " x "
    << d["formats"]["voxel_bits"].get<int>()
    << " bit</td><td>256^3</td><td>256^3 x 16 bit</td></tr>\n"
    << "<tr><td style=\"text-align:left\">frames/s at " << fixed(d["clock_mhz"].get<double>(), 0)
    << " MHz</td><td>" << or_dash(fps, 1, 1) << "</td><td>30</td><td>30</td></tr>\n"
    << "<tr><td style=\"text-align:left\">frames/s at the fmax found</td><td>"
    << or_dash(at(r, "/clock/fps_at_fmax"), 1, 1) << "</td><td>&mdash;</td><td>&mdash;</td></tr>\n"
    << "<tr><td style=\"text-align:left\">M samples/s</td><td>" << rate
    << "</td><td>500</td><td>&mdash;</td></tr>\n</table>\n";

  h << "<h2>Plots</h2>\n";
  for (const json& p : plots["drawn"]) {
    h << figure(p["file"].get<std::string>(), p["caption"].get<std::string>(), 600) << "\n";
  }
  if (!plots["missing"].empty()) {
    h << "<p class=\"note\">Not drawn for this run: ";
    bool first = true;
    for (const json& p : plots["missing"]) {
      h << (first ? "" : "; ") << p["name"].get<std::string>() << " (needs "
        << p["needs"].get<std::string>() << ")";
      first = false;
    }
    h << ".</p>\n";
  }

  if (points.size() > 1) {
    h << "<h2>Every design point</h2>\n<table><tr><th>volume</th><th>P</th><th>W</th>"
         "<th>MHz</th><th>cycles</th><th>frames/s</th><th>bound</th><th>Mbit</th>"
         "<th>DRAM GB/s</th><th>area mm^2</th><th>fmax MHz</th></tr>\n";
    for (const json& p : points) {
      const json& pd = p["design"];
      h << "<tr><td>" << volume_text(pd) << "</td><td>" << pd["pes"] << "</td><td>"
        << pd["slice_path_voxels_per_clock"] << "</td><td>"
        << fixed(pd["clock_mhz"].get<double>(), 0) << "</td><td>"
        << or_dash(at(p, "/frame/cycles"), 1, 0) << "</td><td>"
        << or_dash(at(p, "/frame/fps"), 1, 1) << "</td><td>"
        << (at(p, "/frame/bound").is_string() ? at(p, "/frame/bound").get<std::string>()
                                              : "&mdash;")
        << "</td><td>" << fixed(p["memory_bits_total"].get<double>() / 1e6, 1) << "</td><td>"
        << or_dash(at(p, "/dram/gbytes_per_s_needed"), 1, 2) << "</td><td>"
        << or_dash(at(p, "/area/total_um2"), 1e-6, 2) << "</td><td>"
        << or_dash(at(p, "/clock/fmax_mhz"), 1, 0) << "</td></tr>\n";
    }
    h << "</table>\n";
  }
  h << "</body></html>\n";
  return h.str();
}

}  // namespace erp::app
