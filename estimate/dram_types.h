#pragma once
// The DRAM types erp estimate --dram names: one channel's bus width and transfer rate. The
// sustained efficiency, burst and latency stay constraints/pipeline.json's.

#include <string>

#include "erp/pipeline.h"

namespace erp::estimate {

struct DramType {
  const char* name;
  double bus_bytes, transfers_per_us;
};

inline constexpr DramType kDramTypes[] = {
    {"ddr4-2400", 8, 2400},    // a 64-bit DIMM channel
    {"ddr4-3200", 8, 3200},    // pipeline.json's default
    {"lpddr4-4266", 4, 4266},  // a 32-bit channel
    {"hbm2", 16, 2000},        // one 128-bit channel of a stack
};

// Applies `name` to `params`; throws InputError naming the known types.
void apply_dram_type(const std::string& name, hw::PipelineParams& params);

}  // namespace erp::estimate
