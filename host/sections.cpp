#include "host/sections.h"

#include <algorithm>
#include <string>

#include "reference/error.h"

namespace erp::host {
namespace {

RowSpan within(const RowSpan& s, const hw::WindowAxis& w) {
  return {std::max(s.first, w.first), std::min(s.last, w.first + w.count - 1)};
}

}  // namespace

RowSpan hull(const RowSpan& a, const RowSpan& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.first, b.first), std::max(a.last, b.last)};
}

RowSpan merge_taps(const RowSpan& front, int shift) {
  // Front ray j is centred on ray 2j - shift behind, with taps one either side.
  if (front.empty()) return front;
  return {2 * front.first - shift - 1, 2 * front.last - shift + 1};
}

RowSpan split_parents(const RowSpan& back, int shift) {
  // The resampler's own rule: the first child's first parent to the last child's last.
  if (back.empty()) return back;
  int first[2], last[2];
  hw::split_parents(back.first, shift, first);
  hw::split_parents(back.last, shift, last);
  return {first[0], last[1]};
}

std::vector<RowSpan> section_rows(const hw::FrameRegisters& regs, const RowSpan& out) {
  const int n = static_cast<int>(regs.regions.size());
  std::vector<RowSpan> merged(static_cast<std::size_t>(n));
  merged[0] = within(out, regs.regions[0].y);
  for (int i = 1; i < n; ++i) {
    const hw::RegionRegisters& back = regs.regions[static_cast<std::size_t>(i)];
    merged[static_cast<std::size_t>(i)] =
        within(merge_taps(merged[static_cast<std::size_t>(i - 1)], back.shift_y), back.y);
  }
  if (!regs.front_to_back) return merged;
  // Front to back every region's part is composited under the opacity in front of it, which
  // the split brings from the region before: that region's rays under those parents too.
  std::vector<RowSpan> parts = merged;
  for (int i = n - 1; i >= 1; --i) {
    const hw::RegionRegisters& back = regs.regions[static_cast<std::size_t>(i)];
    RowSpan& front = parts[static_cast<std::size_t>(i - 1)];
    front = within(hull(front, split_parents(parts[static_cast<std::size_t>(i)], back.shift_y)),
                   regs.regions[static_cast<std::size_t>(i - 1)].y);
  }
  return parts;
}

hw::FrameRegisters cut_rows(const hw::FrameRegisters& regs, const std::vector<RowSpan>& rows) {
  hw::FrameRegisters cut = regs;
  for (std::size_t i = 0; i < cut.regions.size(); ++i) {
    hw::RegionRegisters& r = cut.regions[i];
    // A region the strip needs nothing of keeps its window's first row: the ray issuer, the
    // resample lanes and the combine unit walk windows of one row or more, and a row of rays
    // costs a few samples a slice.
    const RowSpan keep = rows[i].empty() ? RowSpan{r.y.first, r.y.first} : rows[i];
    const int skip = keep.first - r.y.first;
    // Ray k of the cut window is ray skip + k of the whole one, on every slice of the region.
    r.step_y.first_position += static_cast<std::int64_t>(skip) * r.step_y.first_spacing;
    r.step_y.position_step += static_cast<std::int64_t>(skip) * r.step_y.spacing_step;
    r.y.first += skip;
    r.y.count = keep.count();
    r.step_y.rays = r.y.count;
  }
  return cut;
}

namespace {

// The most rows any region of a strip of baseplane rows `own` needs.
int widest(const hw::FrameRegisters& regs, const RowSpan& own) {
  int most = 0;
  for (const RowSpan& r : section_rows(regs, own)) most = std::max(most, r.count());
  return most;
}

// Cuts of the baseplane rows (each strip's first row, window-local) into strips none of whose
// regions needs more than `most` rows, greedily from the first row; empty if one row alone
// needs more.
std::vector<int> cuts_within(const hw::FrameRegisters& regs, int most) {
  const hw::WindowAxis base = regs.regions[0].y;
  std::vector<int> cuts;
  for (int from = 0; from < base.count;) {
    if (widest(regs, {base.first + from, base.first + from}) > most) return {};
    int to = from + 1;  // one past the strip's last row
    while (to < base.count && widest(regs, {base.first + from, base.first + to}) <= most) ++to;
    cuts.push_back(from);
    from = to;
  }
  return cuts;
}

}  // namespace

std::vector<Section> plan_sections(const hw::FrameRegisters& regs, int sections) {
  const hw::WindowAxis base = regs.regions.at(0).y;
  if (sections < 1 || sections > base.count) {
    throw InputError("--sections " + std::to_string(sections) + ": the baseplane has " +
                     std::to_string(base.count) + " rows to cut (1 to " +
                     std::to_string(base.count) + " sections)");
  }
  // The strips' regions take turns being the widest (the baseplane's edges at the front, its
  // middle behind, where the rays have doubled): the cuts that make the widest strip of any
  // region as narrow as S strips allow, found by bisecting that width.
  int low = 1, high = widest(regs, {base.first, base.first + base.count - 1});
  while (low < high) {
    const int mid = (low + high) / 2;
    const std::vector<int> cuts = cuts_within(regs, mid);
    if (!cuts.empty() && static_cast<int>(cuts.size()) <= sections) {
      high = mid;
    } else {
      low = mid + 1;
    }
  }
  std::vector<int> cuts = cuts_within(regs, high);
  // Fewer strips than asked: halve the one with the most baseplane rows until there are S.
  while (static_cast<int>(cuts.size()) < sections) {
    int split = 0, rows = 0;
    for (std::size_t i = 0; i < cuts.size(); ++i) {
      const int end = i + 1 < cuts.size() ? cuts[i + 1] : base.count;
      if (end - cuts[i] > rows) rows = end - cuts[i], split = static_cast<int>(i);
    }
    cuts.insert(cuts.begin() + split + 1, cuts[static_cast<std::size_t>(split)] + rows / 2);
  }
  std::vector<Section> out;
  for (std::size_t s = 0; s < cuts.size(); ++s) {
    const int from = cuts[s];
    const int to = s + 1 < cuts.size() ? cuts[s + 1] : base.count;
    const RowSpan own{base.first + from, base.first + to - 1};
    const std::vector<RowSpan> rows = section_rows(regs, own);
    Section section;
    section.regs = cut_rows(regs, rows);
    section.rows_from = own.first - rows[0].first;
    section.rows_to = from;
    section.rows = to - from;
    out.push_back(std::move(section));
  }
  return out;
}

}  // namespace erp::host
