#pragma once
// Volume memory timing: a first-word latency per transaction, then whole bursts at the channel's
// sustained bandwidth.

#include <systemc>

#include "erp/pipeline.h"

namespace erp::tlm_model {

struct DramModel {
  double bus_bytes = 8, transfers_per_us = 3200, efficiency = 0.75, latency_ns = 60,
         burst_bytes = 64;

  static DramModel from(const hw::PipelineParams& p) {
    return {p.dram_bus_bytes, p.dram_transfers_per_us, p.dram_efficiency, p.dram_latency_ns,
            p.dram_burst_bytes};
  }
  double sustained_bytes_per_second() const {
    return bus_bytes * transfers_per_us * 1e6 * efficiency;
  }
  sc_core::sc_time transfer_time(double bytes) const {
    const double bursts = std::ceil(bytes / burst_bytes);
    const double seconds = latency_ns * 1e-9 + bursts * burst_bytes / sustained_bytes_per_second();
    return sc_core::sc_time(seconds * 1e9, sc_core::SC_NS);
  }
};

}  // namespace erp::tlm_model
