#include "tlm/report.h"

#include <algorithm>

#include "host/formats_text.h"
#include "reference/stats.h"
#include "tlm/simulation.h"

namespace erp::tlm_model {
namespace {

nlohmann::json vec(const Vec3& v) { return {v.x, v.y, v.z}; }

long long cycles_of(const sc_time& t, const DesignPoint& d) {
  return static_cast<long long>(t.to_seconds() * d.clock_mhz * 1e6 + 0.5);
}

nlohmann::json dram_json(const FrameCounters& c, double fps, double target_fps) {
  const DramCounters& d = c.dram;
  const long long moved = d.read_bytes + d.write_bytes, needed = d.needed_read + d.needed_write;
  return {{"bytes_per_frame", moved},
          {"read_bytes", d.read_bytes},
          {"write_bytes", d.write_bytes},
          {"overfetch_bytes", moved - needed},
          {"burst_efficiency", moved > 0 ? static_cast<double>(needed) / moved : 1.0},
          {"gbytes_per_s", moved * fps / 1e9},
          {"gbytes_per_s_at_target", moved * target_fps / 1e9},
          {"target_fps", target_fps}};
}

nlohmann::json links_json(const FrameCounters& c, long long cycles) {
  nlohmann::json words = nlohmann::json::array(), bits = nlohmann::json::array();
  double peak = 0;
  for (const LinkCounters& l : c.links) {
    words.push_back(l.words);
    bits.push_back(l.bits);
    if (cycles > 0) peak = std::max(peak, static_cast<double>(l.words) / cycles);
  }
  // By what the words are: per frame over every link, and the busiest link's words a cycle.
  const std::pair<const char*, std::vector<MessageKind>> kinds[] = {
      {"neighbour_voxels", {MessageKind::kLeftColumns, MessageKind::kRightColumns}},
      {"gradients", {MessageKind::kGradients}},
      {"migration", {MessageKind::kMigration}},
      {"merge_taps", {MessageKind::kMergeTaps}},
      {"split_taps", {MessageKind::kSplitTaps}}};
  nlohmann::json by_kind = nlohmann::json::object(), peak_by_kind = nlohmann::json::object();
  for (const auto& [name, members] : kinds) {
    long long total = 0, busiest = 0;
    for (const LinkCounters& l : c.links) {
      long long w = 0;
      for (const MessageKind k : members) w += l.kind_words[static_cast<std::size_t>(k)];
      total += w, busiest = std::max(busiest, w);
    }
    by_kind[name] = total;
    peak_by_kind[name] = cycles > 0 ? static_cast<double>(busiest) / cycles : 0.0;
  }
  return {{"words_per_frame", words},
          {"bits_per_frame", bits},
          {"max_words_per_cycle", peak},
          {"words_per_frame_by_kind", by_kind},
          {"max_words_per_cycle_by_kind", peak_by_kind},
          {"max_hop", c.max_hop},
          {"non_neighbour_words", c.non_neighbour_words}};
}

nlohmann::json pes_json(const FrameCounters& c, const DesignPoint& d, long long cycles) {
  nlohmann::json busy = nlohmann::json::array(), stall = nlohmann::json::array(),
                 use = nlohmann::json::array(), samples = nlohmann::json::array(),
                 banks = nlohmann::json::array(), barrier = nlohmann::json::array(),
                 downstream = nlohmann::json::array(), links = nlohmann::json::array(),
                 mailbox = nlohmann::json::array();
  for (const PeCounters& p : c.pes) {
    const long long b = cycles_of(p.busy, d);
    busy.push_back(b);
    stall.push_back(cycles_of(p.waiting(), d));
    use.push_back(cycles > 0 ? static_cast<double>(b) / cycles : 0.0);
    samples.push_back(p.samples);
    banks.push_back(cycles_of(p.wait_banks, d));
    barrier.push_back(cycles_of(p.wait_barrier, d));
    downstream.push_back(cycles_of(p.wait_downstream, d));
    links.push_back(cycles_of(p.wait_links, d));
    mailbox.push_back(p.mailbox_high_water);
  }
  // stall_cycles: the sampler's waits (banks + barrier + downstream); the compositor's waits
  // for rays over the ring are apart, as the downstream stalls they cause.
  return {{"busy_cycles", busy},
          {"stall_cycles", stall},
          {"utilisation", use},
          {"samples", samples},
          // The ring's deliveries waiting in each PE: messages held at once, and the bound.
          {"mailbox_high_water", mailbox},
          {"mailbox_capacity", c.pes.empty() ? 0 : c.pes.front().mailbox_capacity},
          {"stalls",
           {{"banks", banks}, {"barrier", barrier}, {"downstream", downstream}, {"links", links}}}};
}

// Per slice, cycles from the frame's start to when its last ray was composited on every PE:
// the timeline erp cosim --rtl array reports from the RTL's slice counters.
nlohmann::json slice_end_cycles(const FrameCounters& c, const DesignPoint& d) {
  nlohmann::json out = nlohmann::json::array();
  for (const sc_time& t : c.slice_ends) out.push_back(cycles_of(t - c.start, d));
  return out;
}

}  // namespace

FrameFigures frame_figures(const FrameCounters& c, const DesignPoint& d) {
  FrameFigures f;
  f.cycles = cycles_of(c.end - c.start, d);
  f.seconds = f.cycles * d.period_ns() * 1e-9;
  f.fps = f.seconds > 0 ? 1 / f.seconds : 0;
  f.samples_per_cycle = f.cycles > 0 ? static_cast<double>(c.samples) / f.cycles : 0;
  // The bound: the largest share of the frame of what the PEs spent it on: issuing rays
  // (compute), waiting for their banks (the slice path: DRAM or the load itself, whichever of
  // the two was busier), for rays over the ring (link), or in the resampler (the PEs' lanes, then
  // front to back the combine unit).
  const double frame = (c.end - c.start).to_seconds();
  sc_time compute, banks, links, resample;
  for (const PeCounters& p : c.pes) {
    compute = std::max(compute, p.busy), banks = std::max(banks, p.wait_banks);
    links = std::max(links, p.wait_links), resample = std::max(resample, p.resample);
  }
  const double dram_busy = c.dram.busy_ns * 1e-9 / frame;
  const double load_busy = c.distributor.busy.to_seconds() / frame;
  f.busy["compute"] = compute.to_seconds() / frame;
  f.busy[dram_busy > load_busy ? "dram" : "slice_load"] = banks.to_seconds() / frame;
  f.busy["link"] = links.to_seconds() / frame;
  f.busy["resample"] = (resample + c.combine).to_seconds() / frame;
  f.bound = "compute";
  for (const auto& [name, share] : f.busy) {
    if (share > f.busy[f.bound]) f.bound = name;
  }
  f.utilisation["dram"] = dram_busy;
  f.utilisation["slice_path"] = load_busy;
  for (const LinkCounters& l : c.links) {
    f.utilisation["link"] = std::max(f.utilisation["link"], l.busy.to_seconds() / frame);
  }
  return f;
}

nlohmann::json design_json(const DesignPoint& d) {
  return {{"pes", d.pes},
          {"clock_mhz", d.clock_mhz},
          {"volume", {d.volume[0], d.volume[1], d.volume[2]}},
          {"slice_path_voxels_per_clock", d.slice_path},
          {"banks", d.double_banks ? "double" : "single"},
          {"link_bits_per_clock", d.link_bits},
          {"sections", d.sections},
          {"dram",
           {{"type", d.dram.type()},
            {"channels", d.dram.channels},
            {"layout", layout_name(d.layout)},
            {"brick_voxels", d.brick},
            {"burst_bytes", d.dram.burst_bytes},
            {"sustained_gbytes_per_s", d.dram.bytes_per_second() / 1e9}}},
          {"formats", host::formats_json(d.formats)}};
}

nlohmann::json make_report(const SimResult& result, const std::map<std::string, Capacity>& caps,
                           const SimOptions& sim) {
  const DesignPoint& d = result.design;
  std::size_t worst = 0;
  nlohmann::json frames = nlohmann::json::array();
  std::map<std::string, long long> high_water;
  // DRAM by the frames' major axis: each axis reads the volume along another memory order.
  struct AxisDram {
    long long frames = 0, moved = 0, needed = 0, worst = 0;
  };
  std::map<std::string, AxisDram> by_axis;
  for (std::size_t i = 0; i < result.frames.size(); ++i) {
    const SimFrame& f = result.frames[i];
    const FrameFigures fig = frame_figures(f.counters, d);
    if (fig.cycles > frame_figures(result.frames[worst].counters, d).cycles) worst = i;
    const DramCounters& dc = f.counters.dram;
    const long long moved = dc.read_bytes + dc.write_bytes;
    const long long needed = dc.needed_read + dc.needed_write;
    const std::string axis = f.frame.frame.result.plan.frame.major_axis_name();
    AxisDram& a = by_axis[axis];
    a.frames += 1, a.moved += moved, a.needed += needed, a.worst = std::max(a.worst, moved);
    frames.push_back({{"eye", vec(f.view.eye)},
                      {"major_axis", axis},
                      {"cycles", fig.cycles},
                      {"fps", fig.fps},
                      {"bound", fig.bound},
                      {"samples", f.counters.samples},
                      {"dram_bytes", moved},
                      {"overfetch_bytes", moved - needed},
                      {"burst_efficiency", moved > 0 ? static_cast<double>(needed) / moved : 1.0},
                      {"strips", f.strips},
                      {"strip_ray_rows", f.strip_ray_rows},
                      {"content_hash", host::content_hash_json(f.frame)}});
    for (const auto& [name, bits] : f.counters.high_water_bits) {
      high_water[name] = std::max(high_water[name], bits);
    }
    high_water["slab_buffer"] =
        std::max(high_water["slab_buffer"], f.counters.fetcher.slab_high_water_bits);
  }
  nlohmann::json dram_by_axis = nlohmann::json::object();
  for (const auto& [axis, a] : by_axis) {
    dram_by_axis[axis] = {
        {"frames", a.frames},
        {"bytes_per_frame", a.moved / a.frames},
        {"worst_bytes_per_frame", a.worst},
        {"overfetch_bytes_per_frame", (a.moved - a.needed) / a.frames},
        {"burst_efficiency", a.moved > 0 ? static_cast<double>(a.needed) / a.moved : 1.0}};
  }
  const SimFrame& w = result.frames[worst];
  const FrameFigures fig = frame_figures(w.counters, d);
  nlohmann::json memory = nlohmann::json::object();
  for (const auto& [name, cap] : caps) {
    memory[name] = {{"instances", cap.instances},
                    {"bits_each", cap.bits_each},
                    {"bits_total", cap.bits_total()},
                    {"high_water_bits", high_water[name]}};
  }
  nlohmann::json busy = nlohmann::json::object(), use = nlohmann::json::object();
  for (const auto& [name, share] : fig.busy) busy[name] = share;
  for (const auto& [name, share] : fig.utilisation) use[name] = share;
  nlohmann::json report = {{"design", design_json(d)},
                           {"frame",
                            {{"cycles", fig.cycles},
                             {"seconds", fig.seconds},
                             {"fps", fig.fps},
                             {"samples", w.counters.samples},
                             {"samples_per_cycle", fig.samples_per_cycle},
                             {"bound", fig.bound},
                             {"shares", busy},
                             {"utilisation", use},
                             {"slice_end_cycles", slice_end_cycles(w.counters, d)}}},
                           {"memory", memory},
                           {"dram", dram_json(w.counters, fig.fps, sim.target_fps)},
                           {"links", links_json(w.counters, fig.cycles)},
                           {"pes", pes_json(w.counters, d, fig.cycles)},
                           {"frames", frames},
                           {"summary",
                            {{"frames", result.frames.size()},
                             {"worst_frame", worst},
                             {"volume_uploads", result.uploads},
                             {"upload_bytes", result.upload_bytes}}},
                           {"content_hash", host::content_hash_json(result.frames.front().frame)},
                           {"plan", plan_json(result.frames.front().frame.frame.result.plan)},
                           {"wall_seconds", result.wall_seconds}};
  report["dram"]["by_major_axis"] = dram_by_axis;
  long long samples = 0;
  for (const SimFrame& f : result.frames) samples += f.counters.samples;
  report["simulated_samples_per_wall_second"] =
      result.wall_seconds > 0 ? samples / result.wall_seconds : 0.0;
  if (sim.fault != FaultPlan::Kind::kNone) {
    report["fault"] = {{"fired", w.counters.fault_fired},
                       {"missing_columns", w.counters.missing_columns},
                       {"stray_columns", w.counters.stray_columns}};
  }
  return report;
}

}  // namespace erp::tlm_model
