#include "tlm/strip_rows.h"

#include <algorithm>

#include "hls/sampler/sampler.h"

namespace erp::tlm_model {

std::vector<host::RowSpan> strip_rows(const hw::FrameRegisters& regs) {
  const int ny = regs.dims[1], nz = regs.dims[2];
  const hw::Formats& f = regs.formats;
  std::vector<host::RowSpan> footprint(static_cast<std::size_t>(nz));
  for (const hw::RegionRegisters& r : regs.regions) {
    hw::AxisStepper sx(r.step_x), sy(r.step_y);
    hw::SliceWork work;
    const int slices = r.slice_last - r.slice_first + 1;
    for (int n = 0; n < slices; ++n) {
      if (n > 0) sx.next_slice(r.step_x), sy.next_slice(r.step_y);
      const int z = regs.front_to_back ? r.slice_first + n : r.slice_last - n;
      hw::prepare_slice(r, sx, sy, f, z, work);
      const int index = regs.front_to_back ? z : nz - 1 - z;
      if (work.rows() == 0 || work.columns() == 0) continue;
      // Positions rise or fall along the window: the footprints of both ends bound the rest.
      const int a =
          hw::axis_tap(work.y[static_cast<std::size_t>(work.y_first)].weighted, ny, f).index;
      const int b =
          hw::axis_tap(work.y[static_cast<std::size_t>(work.y_last)].weighted, ny, f).index;
      footprint[static_cast<std::size_t>(index)] = {std::min(a, b), std::max(a, b) + 1};
    }
  }
  if (!regs.shader.phong) return footprint;
  std::vector<host::RowSpan> rows(footprint.size());
  for (int k = 0; k < nz; ++k) {
    host::RowSpan span = footprint[static_cast<std::size_t>(k)];
    if (k > 0) span = host::hull(span, footprint[static_cast<std::size_t>(k - 1)]);
    if (k + 1 < nz) span = host::hull(span, footprint[static_cast<std::size_t>(k + 1)]);
    if (!span.empty()) span = {std::max(0, span.first - 1), std::min(ny - 1, span.last + 1)};
    rows[static_cast<std::size_t>(k)] = span;
  }
  return rows;
}

}  // namespace erp::tlm_model
