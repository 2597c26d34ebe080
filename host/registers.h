#pragma once
// The host driver's side of the fixed-point pipeline: the float plan, transfer function and
// view quantised into the register values and tables the hardware steps with.

#include <memory>

#include "hls/golden/golden.h"
#include "reference/plan.h"
#include "reference/renderer.h"
#include "reference/transfer_function.h"
#include "reference/view.h"

namespace erp::host {

// Throws InputError for widths outside their ranges in constraints/formats.json.
void check_formats(const hw::Formats& f);

// Round-to-nearest quantisation of x into Q(frac_bits).
std::int64_t to_fixed(double x, int frac_bits);

// One axis of one region: the stepper registers for a lattice seen from `eye` (that axis's eye
// coordinate) at eye distance e, the lattice spaced 1 at eye-depth `depth`, stepping from
// `first_slice` in `direction` (+1 or -1 slice per step).
hw::AxisRegisters axis_registers(double eye, const Lattice& lattice, double e, double depth,
                                 int first_slice, int direction, int voxels, int frac_bits);

hw::FrameRegisters make_registers(const RenderPlan& plan, const Camera& camera,
                                  const RenderOptions& options, const hw::Formats& formats);

// The transfer-function table (2^voxel_bits entries, entry i at intensity i / (2^voxel_bits-1))
// and the reflectance table, quantised from the float models.
std::unique_ptr<hw::ShaderTables> make_tables(const TransferFunction& tf, const PhongParams& phong,
                                              const hw::Formats& formats);

// Windowed intensities [0,1] in the render frame -> voxel_bits words.
hw::VoxelMemory quantise_volume(const RenderVolume& volume, const hw::Formats& formats);
// quantise_volume() a slice at a time, into a ring of three slices: slice z and, for the
// gradients, its two neighbours. A frame then keeps no second whole copy of the volume, and
// the slices it samples stay in cache. Slices must be asked for in processing order.
class SliceRing {
 public:
  SliceRing(const RenderVolume& volume, const hw::Formats& formats);
  // Makes slice z resident, and z - 1 and z + 1 (those inside the volume) when `neighbours`;
  // rows of a new slice spread over `pool`'s threads when one is given.
  void hold(int z, bool neighbours, ThreadPool* pool = nullptr);
  // The same, but for slice `later` (a neighbour of z, or none when outside the volume), left
  // for the caller to bring in with quantise_rows() and mark_held(): the gradient pass reads
  // only the rows of that slice each thread quantises itself.
  void hold_except(int z, bool neighbours, int later, ThreadPool* pool = nullptr);
  bool holds(int z) const { return z >= 0 && held_[z % 3] == z; }
  void quantise_rows(int z, int row_begin, int row_end);
  void mark_held(int z) { held_[z % 3] = z; }
  const hw::VoxelMemory& memory() const { return memory_; }

 private:
  const RenderVolume& volume_;
  std::vector<std::uint16_t> words_;  // the word of every code
  hw::VoxelMemory memory_;
  int held_[3] = {-1, -1, -1};  // the slice in each ring slot
};

// The same words for the volume as stored, in index space (x fastest): what the host uploads
// once, for every view.
hw::VoxelMemory quantise_index_volume(const Volume& volume, Window window,
                                      const hw::Formats& formats);

}  // namespace erp::host
