#include "estimate/dram_types.h"

#include "reference/error.h"

namespace erp::estimate {

void apply_dram_type(const std::string& name, hw::PipelineParams& params) {
  std::string known;
  for (const DramType& t : kDramTypes) {
    if (name == t.name) {
      params.dram_bus_bytes = t.bus_bytes;
      params.dram_transfers_per_us = t.transfers_per_us;
      return;
    }
    known += known.empty() ? t.name : std::string(", ") + t.name;
  }
  throw InputError("--dram '" + name + "' is not a known DRAM type (" + known + ")");
}

}  // namespace erp::estimate
