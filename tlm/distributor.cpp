#include "tlm/distributor.h"

// <tlm.h> first: the quantum keeper needs SystemC declared.
#include <tlm.h>
#include <tlm_utils/tlm_quantumkeeper.h>

namespace erp::tlm_model {

Distributor::Distributor(sc_core::sc_module_name name, const DesignPoint& design,
                         TimedFifo<SliceStream>& in, std::vector<TimedFifo<ColumnShare>*> out,
                         std::vector<TimedSignal*> banks_free)
    : sc_core::sc_module(name),
      design_(design),
      in_(in),
      out_(std::move(out)),
      banks_free_(std::move(banks_free)) {
  SC_THREAD(run);
}

void Distributor::run() {
  tlm_utils::tlm_quantumkeeper qk;
  qk.reset();
  const int P = design_.pes;
  const sc_time period(design_.period_ns(), sc_core::SC_NS);
  for (long long seq = 0;; ++seq) {
    // Every PE's bank must be free: the stream is one.
    sc_time ready = clock_of(qk);
    for (TimedSignal* free : banks_free_) ready = std::max(ready, free->await(seq, qk));
    for (TimedFifo<ColumnShare>* f : out_) ready = std::max(ready, f->wait_slot(qk));
    ready_for.publish(seq, ready);
    Stamp in_stamp;
    SliceStream s = in_.get(in_stamp, qk);
    const sc_time start = std::max(ready, in_stamp.first);
    advance_to(qk, start);
    const long long voxels = static_cast<long long>(s.nx) * s.ny;
    const long long clocks = (voxels + design_.slice_path - 1) / design_.slice_path;
    const sc_time end = std::max(start + clocks * period, in_stamp.last);
    const sc_time latency = design_.timing.distributor * period;
    for (int p = 0; p < P; ++p) {
      ColumnShare share;
      share.index = s.index, share.z = s.z;
      share.columns = (s.nx - p + P - 1) / P;
      share.rows = s.ny;
      share.row0 = s.row0;
      share.voxels.resize(static_cast<std::size_t>(share.columns) * s.ny);
      for (int lx = 0; lx < share.columns; ++lx) {
        const int x = lx * P + p;
        std::uint16_t* column = &share.voxels[static_cast<std::size_t>(lx) * s.ny];
        for (int y = 0; y < s.ny; ++y) column[y] = s.voxels[static_cast<std::size_t>(y) * s.nx + x];
      }
      out_[p]->put(std::move(share), {start + latency, end + latency}, qk);
    }
    advance_to(qk, end);
    ++counters_.slices;
    counters_.voxels += voxels;
    counters_.busy += end - start;
  }
}

}  // namespace erp::tlm_model
