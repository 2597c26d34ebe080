#include "host/sections.h"

#include <algorithm>
#include <string>

#include "reference/error.h"

namespace erp::host {
namespace {

int floor_half(int v) { return v >= 0 ? v / 2 : -((1 - v) / 2); }

RowSpan hull(const RowSpan& a, const RowSpan& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.first, b.first), std::max(a.last, b.last)};
}

RowSpan within(const RowSpan& s, const hw::WindowAxis& w) {
  return {std::max(s.first, w.first), std::min(s.last, w.first + w.count - 1)};
}

}  // namespace

RowSpan merge_taps(const RowSpan& front, int shift) {
  // Front ray j is centred on ray 2j - shift behind, with taps one either side.
  if (front.empty()) return front;
  return {2 * front.first - shift - 1, 2 * front.last - shift + 1};
}

RowSpan split_parents(const RowSpan& back, int shift) {
  // Child k continues parent (k + shift) / 2, or averages it with the next when k + shift is odd.
  if (back.empty()) return back;
  const int last = back.last + shift;
  return {floor_half(back.first + shift), floor_half(last) + (last & 1)};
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
    const RowSpan& keep = rows[i];
    const int skip = keep.empty() ? 0 : keep.first - r.y.first;
    // Ray k of the cut window is ray skip + k of the whole one, on every slice of the region.
    r.step_y.first_position += static_cast<std::int64_t>(skip) * r.step_y.first_spacing;
    r.step_y.position_step += static_cast<std::int64_t>(skip) * r.step_y.spacing_step;
    r.y.first += skip;
    r.y.count = keep.count();
    r.step_y.rays = r.y.count;
  }
  return cut;
}

std::vector<Section> plan_sections(const hw::FrameRegisters& regs, int sections) {
  const hw::WindowAxis base = regs.regions.at(0).y;
  if (sections < 1 || sections > base.count) {
    throw InputError("--sections " + std::to_string(sections) + ": the baseplane has " +
                     std::to_string(base.count) + " rows to cut (1 to " +
                     std::to_string(base.count) + " sections)");
  }
  std::vector<Section> out;
  for (int s = 0; s < sections; ++s) {
    const int from = static_cast<int>(static_cast<long long>(base.count) * s / sections);
    const int to = static_cast<int>(static_cast<long long>(base.count) * (s + 1) / sections);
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
