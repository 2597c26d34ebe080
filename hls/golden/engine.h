#pragma once
// The frame's compositing-buffer side, shared by every driver of the golden kernels (the
// untimed golden frame and the SystemC pipeline): region by region it holds the buffer, runs
// the resampler at each boundary, composites rows of prepared slices, and at the end combines
// the front-to-back parts into the baseplane. Row bands of one slice may run concurrently.

#include <functional>
#include <vector>

#include "golden.h"

namespace erp::hw {

class FrameEngine {
 public:
  // A resampler other than the golden one (an RTL model): one merged ray per window.
  using MergeKernel = std::function<void(const std::vector<MergeWindow>& windows, Rgba16* rays)>;
  // Calls body(begin, end) over bands covering rows [0, rows), perhaps concurrently: how a host
  // spreads each region boundary's resampling over its threads.
  using RowRunner = std::function<void(int rows, const std::function<void(int, int)>& body)>;

  FrameEngine(const FrameRegisters& regs, const ShaderTables& tables, const VoxelMemory& volume);

  int regions() const { return static_cast<int>(regs_.regions.size()); }
  // Regions in processing order: back to front (last index first) or front to back.
  int region_at(int step) const { return regs_.front_to_back ? step : regions() - 1 - step; }
  // Slice z of the n-th slice of a region in processing order.
  int slice_at(int region, int n) const;
  int slice_count(int region) const;

  // Enters a region: back to front merges the buffer of the region behind into this one's
  // window (empty at the back); front to back splits the opacity in front into it.
  void begin_region(int region);
  // Composites rows [row_begin, row_end) of a prepared slice of the current region.
  long long composite(const SliceWork& work, int row_begin, int row_end);
  // Leaves the region (front to back: folds its part into the opacity in front).
  void end_region();
  // The baseplane (region 0's window): the buffer, or the front-to-back parts combined.
  RayWindow finish();

  const FrameRegisters& registers() const { return regs_; }
  // Keep every kernel's streams in `record` (composite must then run single-threaded).
  void set_record(StageRecord* record) { record_ = record; }
  // Run every Bartlett merge through `merge` instead of the golden filter.
  void set_merge_kernel(MergeKernel merge) { merge_ = std::move(merge); }
  // Resample row bands through `run` (without one, or with a record, a band is the window).
  void set_row_runner(RowRunner run) { run_rows_ = std::move(run); }
  // The current region's compositing buffer and, front to back, the opacity in front of it,
  // for drivers that run the per-sample kernels themselves.
  Rgba16* buffer() { return buffer_.data(); }
  const std::uint32_t* in_front() const { return regs_.front_to_back ? in_front_.data() : nullptr; }
  const RegionRegisters& region() const { return regs_.regions[current_]; }
  // Resampler work of the last boundary: output rays and taps read outside the source window.
  long long resampled_rays() const { return resampled_rays_; }

 private:
  const FrameRegisters& regs_;
  const ShaderTables& tables_;
  const VoxelMemory& volume_;
  const AlphaRuns alpha_runs_;
  int current_ = -1;
  // Windows of megabytes, read and written once a slice: on huge pages (large_pages.h).
  RayWindow buffer_;                                  // current region's window
  RayWindow spare_;                                   // back to front: the window before, reused
  UninitialisedLargeVector<std::uint32_t> in_front_;  // front to back: opacity in front
  std::vector<RayWindow> parts_;                      // front to back: each region's own part
  long long resampled_rays_ = 0;
  StageRecord* record_ = nullptr;
  MergeKernel merge_;
  RowRunner run_rows_;

  void merge(const Rgba16* src, const RegionRegisters& back, Rgba16* dst,
             const RegionRegisters& front, std::vector<MergeWindow>* recorded);
  void for_rows(int rows, const std::function<void(int, int)>& body) const;
};

}  // namespace erp::hw
