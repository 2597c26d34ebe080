#pragma once
// The golden model's untimed composition: per slice, the ray stepper's positions, the gradient
// slice, and sample -> shade -> composite for a band of rows of the in-volume window. The host
// side (host/) quantises the plan into these registers, runs the regions and threads the rows.

#include <cstdint>
#include <vector>

#include "../compositor/compositor.h"
#include "../gradient_unit/gradient_unit.h"
#include "../ray_stepper/ray_stepper.h"
#include "../resampler/resampler.h"
#include "../sampler/sampler.h"
#include "../shader/shader.h"
#include "ray_row_sampler.h"
#include "reference/large_pages.h"

namespace erp::hw {

struct RegionRegisters {
  std::int32_t slice_first = 0, slice_last = -1;
  WindowAxis x, y;
  std::int32_t shift_x = 0, shift_y = 0;  // continuation of region index-1's rays
  AxisRegisters step_x, step_y;           // from the first slice in processing order
};

struct FrameRegisters {
  Formats formats = kDefaultFormats;
  std::int32_t dims[3] = {0, 0, 0};  // render frame
  // The slice fetcher's address generator: render axis a is volume index axis axis[a],
  // mirrored when flip[a] (the volume stays in DRAM as uploaded, whatever the view).
  std::int32_t axis[3] = {0, 1, 2};
  bool flip[3] = {false, false, false};
  bool front_to_back = false;
  std::uint32_t termination_opacity = 0;  // accum_bits; front to back only
  ShaderRegisters shader;
  std::vector<RegionRegisters> regions;
};

// The volume as volume memory holds it: voxel_bits words in the render frame, x fastest.
// It holds every slice (resident_slices == 0), or a ring of resident_slices slices in which
// slice z sits at z % resident_slices, for a host that streams the volume in slice by slice.
// Either way it is filled whole before it is read, so its pages are not zeroed first.
struct VoxelMemory {
  std::int32_t dims[3] = {0, 0, 0};
  int resident_slices = 0;
  UninitialisedLargeVector<std::uint16_t> words;
  std::size_t slice_offset(int z) const {
    const int at = resident_slices > 0 ? z % resident_slices : z;
    return static_cast<std::size_t>(at) * dims[0] * dims[1];
  }
  const std::uint16_t* slice(int z) const { return &words[slice_offset(z)]; }
  std::uint16_t* slice(int z) { return &words[slice_offset(z)]; }
};

// What one slice needs: positions of every window ray along each axis, the in-volume window
// (first/last index into those), and the gradient slice when shading.
// A compositing window's rays. Left unset when allocated or grown: the frame engine writes every
// ray of a window it allocates (clearing it where a window starts empty), over the host's threads.
using RayWindow = UninitialisedLargeVector<Rgba16>;

struct SliceWork {
  int z = 0;
  std::vector<AxisPosition> x, y;
  int x_first = 0, x_last = -1, y_first = 0, y_last = -1;
  std::vector<std::int32_t> gx, gy, gz;
  long long columns() const { return x_last >= x_first ? x_last - x_first + 1 : 0; }
  long long rows() const { return y_last >= y_first ? y_last - y_first + 1 : 0; }
};

// Per-stage streams of a frame, kept for replaying through the RTL kernels: every beat each
// kernel saw and produced. Recording runs single-threaded.
struct StageRecord {
  struct Stepper {
    AxisRegisters regs;
    int slices = 0;
  };
  struct Slice {
    int nx = 0, ny = 0;
    std::vector<std::uint16_t> voxels;
    std::vector<SamplerRequest> requests;
    std::vector<std::uint16_t> samples;
  };
  std::vector<Stepper> steppers;
  std::vector<Slice> slices;
  std::vector<ShaderRequest> shader_in;
  std::vector<Rgba16> shader_out;
  std::vector<CompositorBeat> compositor_in;  // back to front
  std::vector<Rgba16> compositor_out;
  std::vector<MergeWindow> merge_in;
  std::vector<Rgba16> merge_out;
};

// Steps both axes to the current slice and finds the in-volume window.
void prepare_slice(const RegionRegisters& region, const AxisStepper& sx, const AxisStepper& sy,
                   const Formats& f, int z, SliceWork& work);

// The in-volume window of a slice whose positions (work.x, work.y) are already stepped.
void find_in_volume_window(SliceWork& work);

// Every gradient of a slice from gradient_component(). work.gx/gy/gz must already hold a
// slice; row bands may run concurrently.
void gradient_rows(const VoxelMemory& volume, int z, int row_begin, int row_end, SliceWork& work);

// Samples rows [row_begin, row_end) of the in-volume window into the region's compositing
// buffer (window-indexed). Front to back, the buffer holds the region's own part of each ray
// and `in_front` the opacity in front of the region; rays past the termination opacity are
// skipped. `alpha` lists the table's opaque runs (alpha_runs()). Returns the samples taken.
long long composite_rows(const FrameRegisters& regs, const ShaderTables& tables,
                         const RegionRegisters& region, const VoxelMemory& volume,
                         const SliceWork& work, int row_begin, int row_end, Rgba16* buffer,
                         const std::uint32_t* in_front, const AlphaRuns& alpha,
                         StageRecord* record = nullptr);

}  // namespace erp::hw
