#pragma once

#include <vector>

#include "reference/large_pages.h"
#include "reference/plan.h"
#include "reference/thread_pool.h"
#include "reference/transfer_function.h"

namespace erp {

// The compositing buffer of one region: premultiplied RGBA per ray of the region's window,
// x fastest. Ray (kx, ky) of the lattice lives at (kx - x.lo, ky - y.lo).
struct RayBuffer {
  Lattice x, y;
  UninitialisedLargeVector<Rgba> rays;

  RayBuffer() = default;
  // Every ray empty; the rows are cleared over `pool` when given, which also spreads the first
  // touch of the pages over the threads that will fill them.
  RayBuffer(const Lattice& lx, const Lattice& ly, ThreadPool* pool = nullptr);
  // The window of (lx, ly), its rays left as they are: for a buffer written whole next. Reusing
  // one buffer's storage region after region spares zeroing and faulting in a fresh one.
  void reshape(const Lattice& lx, const Lattice& ly) {
    x = lx, y = ly;
    rays.resize(static_cast<std::size_t>(lx.count()) * ly.count());
  }
  int nx() const { return x.count(); }
  int ny() const { return y.count(); }
  Rgba& at_local(int ix, int iy) { return rays[static_cast<std::size_t>(iy) * nx() + ix]; }
  const Rgba& at_local(int ix, int iy) const {
    return rays[static_cast<std::size_t>(iy) * nx() + ix];
  }
};

// Two baseplanes of the same window (say fixed against float) before the warp: RGBA channels
// scaled to 8-bit levels (x 255, not rounded), over covered rays (alpha > 0 in either).
struct BaseplaneDifference {
  double psnr_db = 0;  // peak 255
  double max_abs = 0;  // largest channel difference, in 8-bit levels
  long long covered_rays = 0;
};
// Throws std::invalid_argument when the windows differ.
BaseplaneDifference compare_baseplanes(const RayBuffer& a, const RayBuffer& b);

// Region boundary, back to front: ray j of `front` becomes the 3x3 Bartlett filter (1/4, 1/2,
// 1/4 per axis) of the rays around its centre 2j - shift of `back`; rays outside `back`'s window
// count as empty. `back` is region i's buffer, `front` the lattices of region i-1.
// Rows are spread over `pool` when given.
RayBuffer bartlett_merge(const RayBuffer& back, const Region& back_region, const Region& front,
                         ThreadPool* pool = nullptr);
// The same into `out`, with `scratch` for the filtered rows between the passes; both are
// reshaped, so buffers kept from a larger region are filled without being allocated again. With
// `along`, the rows are split over the pool as that balance splits its rows (a renderer's split
// of its ray buffers), so each thread filters the rays it holds.
void bartlett_merge_into(const RayBuffer& back, const Region& back_region, const Region& front,
                         RayBuffer& out, RayBuffer& scratch, ThreadPool* pool = nullptr,
                         const ThreadPool::Balance* along = nullptr);

// Region boundary, front to back: every ray of `back` (region i) either continues a ray of
// `front` (region i-1) or starts between two (four) of them and takes their bilinear average;
// rays of `front`'s window that are missing count as empty. The transpose of the merge.
RayBuffer bilinear_split(const RayBuffer& front, const Region& back_region,
                         ThreadPool* pool = nullptr);

}  // namespace erp
