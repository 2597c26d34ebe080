#include "tlm/design_point.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "reference/error.h"

namespace erp::tlm_model {

const char* layout_name(DramLayout layout) {
  return layout == DramLayout::kLinear ? "linear" : "bricked";
}

DramLayout parse_layout(const std::string& name) {
  if (name == "linear") return DramLayout::kLinear;
  if (name == "bricked") return DramLayout::kBricked;
  throw InputError("--dram-layout '" + name + "' must be linear or bricked");
}

std::string DramTiming::type() const {
  char text[64];
  std::snprintf(text, sizeof text, "%g B x %g MT/s", bus_bytes, transfers_per_us);
  return text;
}

DesignPoint make_design_point(const hw::PipelineParams& p, const hw::Formats& formats,
                              const std::array<int, 3>& volume) {
  DesignPoint d;
  d.formats = formats;
  d.volume = volume;
  d.pes = static_cast<int>(p.pes);
  d.slice_path = static_cast<int>(p.slice_path_voxels_per_clock);
  if (d.slice_path == 0) d.slice_path = d.pes;
  d.double_banks = p.banks_double != 0;
  d.layout = p.dram_layout != 0 ? DramLayout::kBricked : DramLayout::kLinear;
  d.brick = static_cast<int>(p.brick_voxels);
  d.dram.channels = static_cast<int>(p.dram_channels);
  d.dram.bus_bytes = p.dram_bus_bytes;
  d.dram.transfers_per_us = p.dram_transfers_per_us;
  d.dram.efficiency = p.dram_efficiency;
  d.dram.latency_ns = p.dram_latency_ns;
  d.dram.burst_bytes = static_cast<int>(p.dram_burst_bytes);
  d.link_bits = static_cast<int>(p.link_bits_per_clock);
  d.link_latency = static_cast<int>(p.link_latency_cycles);
  d.fifo_depth = static_cast<int>(p.fifo_depth_rows);
  StageTiming& t = d.timing;
  t.ii = static_cast<int>(p.pe_initiation_interval);
  t.distributor = static_cast<int>(p.distributor_latency);
  t.gradient = static_cast<int>(p.gradient_latency);
  t.stepper = static_cast<int>(p.stepper_latency);
  t.sampler = static_cast<int>(p.sampler_latency);
  t.shader = static_cast<int>(p.shader_latency);
  t.test = static_cast<int>(p.test_latency);
  t.compositor = static_cast<int>(p.compositor_latency);
  t.resampler = static_cast<int>(p.resampler_latency);
  t.sequencer = static_cast<int>(p.sequencer_latency);
  t.lane_turn = static_cast<int>(p.lane_column_turn);
  t.split_turn = static_cast<int>(p.split_column_turn);
  t.combine = static_cast<int>(p.combine_latency);
  d.clock_mhz = p.clock_mhz;
  d.window_rays_per_axis = p.window_rays_per_axis;
  d.sections = static_cast<int>(p.sections);
  d.section_halo_rays = static_cast<int>(p.section_halo_rays);
  d.sram_budget_mbit = p.sram_budget_mbit;
  return d;
}

int window_capacity(const DesignPoint& d, int n) {
  return static_cast<int>(std::ceil(d.window_rays_per_axis * n)) + 4;
}

int section_ray_rows(const DesignPoint& d, int n) {
  const int window = window_capacity(d, n);
  if (d.sections <= 1) return window;
  // Up to twice an even share: the baseplane's edge rows are the front region's alone, while
  // its middle rows fan out into every region behind, so no cut gives each region an even share
  // (host/sections.cpp cuts for the narrowest widest strip).
  const int share = (window + d.sections - 1) / d.sections;
  return std::min(window, 2 * share + 2 * d.section_halo_rays);
}

int section_voxel_rows(const DesignPoint& d, int n) {
  if (d.sections <= 1) return n;
  return std::min(n, section_ray_rows(d, n) + 6);
}

long long total_bits(const DesignPoint& d) {
  long long bits = 0;
  for (const auto& [name, c] : capacities(d)) bits += c.bits_total();
  return bits;
}

void resolve_sections(DesignPoint& d) {
  if (d.sections != 0) return;
  constexpr int kMostSections = 64;
  const double budget = d.sram_budget_mbit * 1e6;
  for (int s = 1; s <= kMostSections; ++s) {
    d.sections = s;
    if (static_cast<double>(total_bits(d)) <= budget) return;
  }
  char text[160];
  std::snprintf(text, sizeof text,
                "--sections auto: even %d sections need %.1f Mbit on chip, over the %.3g Mbit "
                "budget (--sram-budget-mbit)",
                kMostSections, static_cast<double>(total_bits(d)) / 1e6, d.sram_budget_mbit);
  throw InputError(text);
}

int bank_columns(const DesignPoint& d, int window_x) {
  // A PE holds every P-th voxel column, and ER's rays are 1/2 to 1 voxel apart: at most
  // ceil(window/P) ray columns, plus two at each edge of the interleave.
  return (window_x + d.pes - 1) / d.pes + 4;
}

int own_columns(const DesignPoint& d, int nx) { return (nx + d.pes - 1) / d.pes; }

std::map<std::string, Capacity> capacities(const DesignPoint& d) {
  const long long P = d.pes;
  // The render frame's slice axes are two of the volume's three, whichever is the major one:
  // each capacity is the largest over the three orientations.
  long long slice_voxels = 0, bank_rays = 0, lane_columns = 0, slice_area = 0;
  const int v[3] = {d.volume[0], d.volume[1], d.volume[2]};
  for (int major = 0; major < 3; ++major) {
    const int a = major == 0 ? 1 : 0, b = major == 2 ? 1 : 2;
    for (auto [nx, ny] : {std::pair<int, int>{v[a], v[b]}, std::pair<int, int>{v[b], v[a]}}) {
      // Sectioned, a slot holds a strip's rows of the slice and a bank a strip's ray rows.
      const long long rows = section_voxel_rows(d, ny);
      slice_voxels = std::max(slice_voxels, static_cast<long long>(own_columns(d, nx)) * rows);
      const long long wx = window_capacity(d, nx);
      bank_rays = std::max(bank_rays,
                           static_cast<long long>(bank_columns(d, wx)) * section_ray_rows(d, ny));
      lane_columns = std::max<long long>(lane_columns, bank_columns(d, wx));
      // The slab: whole bricks over the strip's rows, which may straddle one more brick.
      const long long brick_rows =
          d.sections <= 1 ? ny
                          : std::min<long long>(ny, ((rows + d.brick - 1) / d.brick + 1) * d.brick);
      slice_area = std::max(slice_area, static_cast<long long>(nx) * brick_rows);
    }
  }
  const int own_slots = 3;  // z-1, z, z+1 of the gradient stencil, one being written
  const int planes = d.double_banks ? 2 : 1;
  const long long ray_slot = d.ray_bits() + d.opacity_bits();  // front to back carries both
  std::map<std::string, Capacity> c;
  c["column_banks"] = {P, own_slots * slice_voxels * d.voxel_bits()};
  // Left neighbours for the gradient stencil (the slice being streamed and the one before), right
  // ones for the bilinear footprint and the stencil.
  c["neighbour_columns"] = {P, (2LL + d.right_column_slots()) * slice_voxels * d.voxel_bits()};
  c["gradient_planes"] = {P, planes * slice_voxels * 3LL * d.gradient_bits()};
  c["neighbour_gradients"] = {P, planes * slice_voxels * 3LL * d.gradient_bits()};
  // Two banks: a merge reads one region's window and writes the next one's.
  c["compositing_buffer"] = {P, 2 * bank_rays * ray_slot};
  // Three source rows of a lane's columns and their two x neighbours.
  c["resampler_line_buffers"] = {P, 3 * (lane_columns + 2) * ray_slot};
  // The FIFOs between a PE's stages, fifo_depth scanline bursts of a PE's share of a row each,
  // with the beats the PE's FIFOs carry: the ray's two positions (stepper -> sampler); a sample
  // and its gradient (sampler -> shader); a colour and the transparency flag (shader ->
  // compositor).
  const long long burst_beats = static_cast<long long>(d.fifo_depth) * lane_columns;
  c["row_fifos"] = {P, burst_beats * kRowBeatBits};
  c["sample_fifos"] = {P, burst_beats * d.sample_beat_bits()};
  c["colour_fifos"] = {P, burst_beats * d.colour_beat_bits()};
  // The RGBA and reflectance tables, and the reciprocal square root's seed ROM.
  c["shader_tables"] = {P, (1LL << d.formats.voxel_bits) * d.rgba_entry_bits() +
                               (1LL << d.formats.normal_bits) * d.reflectance_entry_bits() +
                               (1LL << d.formats.rsqrt_index_bits) * (d.formats.rsqrt_bits + 1)};
  if (d.layout == DramLayout::kBricked) {
    c["slab_buffer"] = {1, static_cast<long long>(d.brick) * slice_area * d.voxel_bits()};
  }
  return c;
}

}  // namespace erp::tlm_model
