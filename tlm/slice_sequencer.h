#pragma once
// The control block's slice sequencer: every PE reports when its sampler has issued the last
// ray of a slice, and when its compositor has finished the transition into the next (the ray
// columns that change owner out and in, or between regions the resample lane); the next slice
// starts on every PE once all have done both (Cube-4 lockstep, as the RTL's slice barrier), so
// a slice costs its busiest PE.

// <tlm.h> first: the quantum keeper needs SystemC declared.
#include <tlm.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include <algorithm>
#include <map>
#include <systemc>
#include <utility>
#include <vector>

#include "tlm/timed_channel.h"

namespace erp::tlm_model {

class SliceSequencer {
 public:
  // `moves[k]`: whether the transition into slice k has anything to wait for (a single PE
  // within a region moves nothing, as the RTL's issuer knows from P).
  void begin_frame(int pes, int slices, const sc_time& start, const sc_time& latency,
                   std::vector<char> moves) {
    pes_ = pes, start_ = start, latency_ = latency;
    moves_ = std::move(moves);
    reported_.assign(slices, 0);
    latest_.assign(slices, sc_core::SC_ZERO_TIME);
    moved_.assign(slices, 0);
    latest_moved_.assign(slices, sc_core::SC_ZERO_TIME);
  }
  // The PE's transition into `slice` is complete at `t`.
  void moved(int slice, const sc_time& t) {
    ++moved_[slice];
    latest_moved_[slice] = std::max(latest_moved_[slice], t);
    if (moved_[slice] == pes_) all_.notify(sc_core::SC_ZERO_TIME);
  }
  void issued(int slice, const sc_time& t) {
    ++reported_[slice];
    latest_[slice] = std::max(latest_[slice], t);
    if (reported_[slice] == pes_) all_.notify(sc_core::SC_ZERO_TIME);
  }
  // When slice `slice` may start: the first once every PE has cleared its first window, the
  // others once every PE has issued the one before and moved into this one.
  sc_time go(int slice, tlm_utils::tlm_quantumkeeper& qk) {
    if (slice == 0) {  // once every PE's first window is clear
      while (moved_[0] < pes_) {
        if (sync_first(qk)) continue;
        sc_core::wait(all_);
      }
      return std::max(start_, latest_moved_[0]);
    }
    const bool moves = moves_[slice] != 0;
    while (reported_[slice - 1] < pes_ || (moves && moved_[slice] < pes_)) {
      if (sync_first(qk)) continue;
      sc_core::wait(all_);
    }
    return std::max(latest_[slice - 1], moves ? latest_moved_[slice] : sc_core::SC_ZERO_TIME) +
           latency_;
  }

  // After go(slice): when every PE had issued the slice before (plus the latency), the part of
  // the barrier that is not the migration's.
  sc_time issued_by(int slice) const { return slice == 0 ? start_ : latest_[slice - 1] + latency_; }

 private:
  int pes_ = 1;
  sc_time start_, latency_;
  std::vector<int> reported_, moved_;
  std::vector<char> moves_;
  std::vector<sc_time> latest_, latest_moved_;
  sc_core::sc_event all_;
};

// A barrier keyed by step: every PE arrives with its time; all leave at the latest plus a
// latency (front to back, every PE finishing a region and then its part leaving the banks).
class Barrier {
 public:
  void begin_frame(int pes, const sc_time& latency) {
    pes_ = pes, latency_ = latency;
    arrived_.clear();
  }
  void arrive(int step, const sc_time& t) {
    auto& a = arrived_[step];
    ++a.first;
    a.second = std::max(a.second, t);
    if (a.first == pes_) all_.notify(sc_core::SC_ZERO_TIME);
  }
  sc_time await(int step, tlm_utils::tlm_quantumkeeper& qk) {
    while (arrived_[step].first < pes_) {
      if (sync_first(qk)) continue;
      sc_core::wait(all_);
    }
    return arrived_[step].second + latency_;
  }

 private:
  int pes_ = 1;
  sc_time latency_;
  std::map<int, std::pair<int, sc_time>> arrived_;
  sc_core::sc_event all_;
};

}  // namespace erp::tlm_model
