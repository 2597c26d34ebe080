#include "tlm/frame_placement.h"

#include <algorithm>
#include <string>

#include "reference/error.h"
#include "tlm/frame_job.h"
#include "tlm/register_map.h"

namespace erp::tlm_model {
namespace {

std::uint64_t aligned(std::uint64_t bytes, std::uint64_t to) { return (bytes + to - 1) / to * to; }

// A strip whose window (its share and its halo) the compositing buffer cannot hold is refused,
// naming the strip.
void check_strips(const std::vector<host::Section>& strips, const DesignPoint& d) {
  if (strips.size() <= 1) return;
  for (std::size_t s = 0; s < strips.size(); ++s) {
    const hw::FrameRegisters& regs = strips[s].regs;
    const int cy = section_ray_rows(d, regs.dims[1]);
    for (const hw::RegionRegisters& r : regs.regions) {
      if (r.y.count > cy) {
        throw InputError("strip " + std::to_string(s) + " of " + std::to_string(strips.size()) +
                         " needs " + std::to_string(r.y.count) +
                         " ray rows; the compositing buffer holds " + std::to_string(cy) +
                         " a strip (section_halo_rays in constraints/pipeline.json)");
      }
    }
  }
}

}  // namespace

FramePlacement place_frame(const hw::FrameRegisters& regs, const DesignPoint& design,
                           std::uint64_t parts_start, std::vector<std::uint32_t> table_words) {
  FramePlacement p;
  p.sections = host::plan_sections(regs, design.sections);
  check_strips(p.sections, design);
  const std::uint64_t burst = static_cast<std::uint64_t>(design.dram.burst_bytes);
  std::uint64_t parts_end = parts_start;
  for (const host::Section& strip : p.sections) {
    parts_end = std::max(
        parts_end,
        part_bases(strip.regs, parts_start, design.ray_bytes(), design.dram.burst_bytes).back());
  }
  const hw::RegionRegisters& base = regs.regions[0];
  const std::uint64_t baseplane = p.sections.size() == 1 ? parts_start : parts_end;
  p.end = std::max(parts_end, aligned(baseplane + static_cast<std::uint64_t>(base.x.count) *
                                                      base.y.count * design.ray_bytes(),
                                      burst));
  for (const host::Section& strip : p.sections) {
    p.host.section_words.push_back(encode_section(
        {baseplane, strip.rows_from, strip.rows_to, strip.rows, base.y.count, strip.regs}));
  }
  p.host.table_words = std::move(table_words);
  p.host.columns = base.x.count;
  p.host.rows = base.y.count;
  p.host.baseplane_address = baseplane;
  return p;
}

}  // namespace erp::tlm_model
