#pragma once
// Where a frame's strips lie in DRAM and what the host driver writes for them: each strip's
// region parts from `parts_start`, one strip at a time; unsectioned the baseplane is region 0's
// part, sectioned it lies after the largest strip's parts, each strip writing its own rows.
// Shared by erp sim and erp cosim --rtl array, which must lay a frame out alike.

#include <cstdint>
#include <vector>

#include "hls/golden/golden.h"
#include "host/sections.h"
#include "tlm/design_point.h"
#include "tlm/host_driver.h"

namespace erp::tlm_model {

struct FramePlacement {
  std::vector<host::Section> sections;  // design.sections strips (1: the whole frame)
  HostFrame host;                       // every strip's image, the tables, the baseplane
  std::uint64_t end = 0;                // the first byte past the frame's parts and baseplane
};

// Throws InputError when a strip needs more ray rows than the design's buffer holds a strip.
FramePlacement place_frame(const hw::FrameRegisters& regs, const DesignPoint& design,
                           std::uint64_t parts_start, std::vector<std::uint32_t> table_words);

}  // namespace erp::tlm_model
