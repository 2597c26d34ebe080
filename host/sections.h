#pragma once
// Sections: the baseplane's ray window cut into S strips of rows, each rendered through the
// whole depth before the next, so the compositing buffer and the column banks hold one strip
// (VolumePro 500's sectioning, Pfister et al. 1999). A strip is an ordinary frame whose regions'
// windows are cut to the rows it needs: its own baseplane rows and the halo the region
// resampling reads around them (computed again, not kept), so every ray it writes is the
// unsectioned frame's bit for bit.

#include <vector>

#include "hls/golden/golden.h"

namespace erp::host {

struct Section {
  hw::FrameRegisters regs;  // the frame, each region's window cut to the rows this strip needs
  // The rows of the frame's baseplane this strip writes: window-local in the strip's region 0
  // (`rows_from`) and in the whole baseplane (`rows_to`), `rows` of them.
  int rows_from = 0, rows_to = 0, rows = 0;
};

// Rows [first, last] of a lattice axis, absolute (as WindowAxis::first counts them).
struct RowSpan {
  int first = 0, last = -1;
  bool empty() const { return last < first; }
  int count() const { return empty() ? 0 : last - first + 1; }
};

// The smallest span holding both (an empty one adds nothing).
RowSpan hull(const RowSpan& a, const RowSpan& b);

// The rays a Bartlett merge into rows `front` of region i - 1 reads in region i (`shift`: region
// i's shift_y); and the parents a bilinear split into rows `back` of region i reads in region
// i - 1.
RowSpan merge_taps(const RowSpan& front, int shift);
RowSpan split_parents(const RowSpan& back, int shift);

// The rows each region of a strip needs for baseplane rows `out` (absolute in region 0): back
// to front what the merges read, region by region; front to back also the rows whose opacity
// in front the splits read (the combine's merges then read the first set).
std::vector<RowSpan> section_rows(const hw::FrameRegisters& regs, const RowSpan& out);

// The frame in `sections` strips of the baseplane's rows, cut so that the most rows any strip
// needs in any region is as few as S strips allow.
// Throws InputError when there are more strips than baseplane rows.
std::vector<Section> plan_sections(const hw::FrameRegisters& regs, int sections);

// The frame with each region's window cut to `rows` (absolute, within the window): the y
// stepper's first position moved to the first row kept, exactly. A region with no rows to keep
// keeps its first row: no window is empty.
hw::FrameRegisters cut_rows(const hw::FrameRegisters& regs, const std::vector<RowSpan>& rows);

}  // namespace erp::host
