#pragma once
// One design point of the modelled hardware: P, the slice path, the banks, DRAM and its
// layout, the ring links, every stage's II and latency, and the formats. Built from
// constraints/pipeline.json (or --constraints) and the run's options; every word width in it
// comes from the formats (rule 7).

#include <array>
#include <map>
#include <string>

#include "erp/formats.h"
#include "erp/pipeline.h"

namespace erp::tlm_model {

enum class DramLayout { kLinear, kBricked };
const char* layout_name(DramLayout layout);
DramLayout parse_layout(const std::string& name);  // throws InputError

struct DramTiming {
  int channels = 1;
  double bus_bytes = 8, transfers_per_us = 3200, efficiency = 0.75, latency_ns = 60;
  int burst_bytes = 64;
  double bytes_per_second() const {
    return channels * bus_bytes * transfers_per_us * 1e6 * efficiency;
  }
  std::string type() const;  // e.g. "8 B x 3200 MT/s"
};

struct StageTiming {
  int ii = 1;
  int distributor = 2, gradient = 3, stepper = 2, sampler = 5, shader = 53, test = 1,
      compositor = 2, resampler = 2, sequencer = 1, lane_turn = 5, split_turn = 3, combine = 5;
  // The resample lane's clocks per new column it fills, beyond a ray a clock.
  int column_turn(bool front_to_back) const { return front_to_back ? split_turn : lane_turn; }
};

struct DesignPoint {
  hw::Formats formats = hw::kDefaultFormats;
  std::array<int, 3> volume{0, 0, 0};  // index dims of the uploaded volume
  int pes = 8;
  int slice_path = 8;  // W, voxels per clock into the distributor
  bool double_banks = true;
  DramLayout layout = DramLayout::kLinear;
  int brick = 8;
  DramTiming dram;
  int link_bits = 80, link_latency = 2;
  int fifo_depth = 4;
  StageTiming timing;
  double clock_mhz = 200;
  double window_rays_per_axis = 2.5;
  int sections = 1;  // S strips of baseplane rows (0: not yet resolved from the budget)
  int section_halo_rays = 8;
  double sram_budget_mbit = 8;

  double period_ns() const { return 1e3 / clock_mhz; }
  // Slots of a PE's right-neighbour columns, as slice_store.sv holds them: double-banked, the
  // sampler's x + 1 corner (slice k - 2), the stencil's x + 1 (k - 1) and slice k arriving.
  int right_column_slots() const { return double_banks ? 3 : 1; }
  // Word widths, from the formats.
  int voxel_bits() const { return formats.voxel_bits; }
  int gradient_bits() const { return formats.voxel_bits + 2; }  // 2 * difference, signed
  int ray_bits() const { return 4 * formats.accum_bits; }       // premultiplied RGBA
  int opacity_bits() const { return formats.accum_bits; }       // front to back: in front
  int dram_voxel_bytes() const { return (formats.voxel_bits + 7) / 8; }
  int ray_bytes() const { return (ray_bits() + 7) / 8; }
  // The beats of the FIFOs between a PE's stages (besides the row FIFO's kRowBeatBits): a
  // sample and its gradient; a colour and the transparency flag.
  int sample_beat_bits() const {
    return voxel_bits() + 3 * (gradient_bits() + formats.gradient_frac_bits);
  }
  int colour_beat_bits() const { return ray_bits() + 1; }
  // The shader tables' entries: RGB and alpha; shade and highlight.
  int rgba_entry_bits() const { return 3 * formats.colour_bits + formats.alpha_bits; }
  int reflectance_entry_bits() const { return 2 * formats.reflectance_bits; }
};

// A row FIFO beat: the ray's two positions.
constexpr int kRowBeatBits = 64;

// Builds the design point of `params` for a volume; `pes` and `slice_path` (0: from params,
// W 0 means P) and the rest as given. Throws InputError for values out of range.
DesignPoint make_design_point(const hw::PipelineParams& params, const hw::Formats& formats,
                              const std::array<int, 3>& volume);

// What a structure holds: instances of bits_each, from the design point.
struct Capacity {
  long long instances = 0, bits_each = 0;
  long long bits_total() const { return instances * bits_each; }
};

// Every on-chip structure's capacity for a design point (rule 5), by name: column_banks,
// neighbour_columns, gradient_planes, neighbour_gradients, compositing_buffer,
// resampler_line_buffers, row_fifos, sample_fifos, colour_fifos, shader_tables, slab_buffer
// (bricked only).
std::map<std::string, Capacity> capacities(const DesignPoint& d);

// The largest ray window per axis the compositing buffer is sized for, for an axis of n voxels.
int window_capacity(const DesignPoint& d, int n);
// The ray rows of a strip's window the compositing buffer holds (all of the window's
// capacity unsectioned; sectioned, twice an even share of it and the halo at both edges), for
// an axis of n voxels.
int section_ray_rows(const DesignPoint& d, int n);
// The voxel rows of a slice a column bank slot holds: every row unsectioned; a strip's rays
// (at most a voxel apart), their bilinear footprint, the gradient stencil and two slices' drift.
int section_voxel_rows(const DesignPoint& d, int n);
// Every structure's bits together, as capacities() gives them.
long long total_bits(const DesignPoint& d);
// Sections 0 (auto) becomes the fewest strips, 1 to 64, whose total_bits fit sram_budget_mbit.
// Throws InputError when none does.
void resolve_sections(DesignPoint& d);

// Ray columns one PE's bank holds at most for a window `window_x` rays wide.
int bank_columns(const DesignPoint& d, int window_x);
// Voxel columns a PE holds of a slice `nx` wide.
int own_columns(const DesignPoint& d, int nx);

}  // namespace erp::tlm_model
