#pragma once
// The distributor: takes the slice path's W voxels per clock and routes voxel column x to PE
// (x mod P) (Cube-4 interleaving), into each PE's column-bank write port. One stream feeds
// every PE, so a PE that cannot take its share holds the whole slice back.

#include <systemc>
#include <vector>

#include "tlm/design_point.h"
#include "tlm/slice_stream.h"
#include "tlm/timed_channel.h"

namespace erp::tlm_model {

struct DistributorCounters {
  long long slices = 0, voxels = 0;
  sc_time busy;  // streaming time summed over slices
};

class Distributor : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(Distributor);
  Distributor(sc_core::sc_module_name name, const DesignPoint& design, TimedFifo<SliceStream>& in,
              std::vector<TimedFifo<ColumnShare>*> out, std::vector<TimedSignal*> banks_free);

  // Per slice (slice-path count): when the distributor can stream it, every PE's bank free;
  // the fetcher's DRAM read is timed to it (the path has no slice buffer).
  TimedSignal ready_for;

  const DistributorCounters& counters() const { return counters_; }
  void reset_counters() { counters_ = {}; }

 private:
  void run();

  const DesignPoint& design_;
  TimedFifo<SliceStream>& in_;
  std::vector<TimedFifo<ColumnShare>*> out_;
  std::vector<TimedSignal*> banks_free_;
  DistributorCounters counters_;
};

}  // namespace erp::tlm_model
