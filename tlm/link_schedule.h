#pragma once
// One channel of one ring link, one way: it carries a word a clock, from whichever message has
// a word waiting (the RTL's links pass words through word by word, interleaved with the PE's
// own). A message reserves the first free clocks at or after the time its first word is there,
// filling gaps other messages left, whatever order the PEs' processes happen to send in, so a
// long message reserved first does not hold back a short one that was ready earlier.

#include <iterator>
#include <map>
#include <systemc>

namespace erp::tlm_model {

class LinkSchedule {
 public:
  struct Span {
    sc_core::sc_time first, last;  // the first word's clock, and the end of the last word's
  };

  // Reserves `clocks` clocks of `period` from `earliest` on, in the free gaps.
  Span reserve(const sc_core::sc_time& earliest, long long clocks, const sc_core::sc_time& period) {
    Span span{earliest, earliest};
    bool started = false;
    sc_core::sc_time at = earliest;
    while (clocks > 0) {
      at = after_busy(at);
      const auto next = busy_.lower_bound(at);
      long long take = clocks;
      if (next != busy_.end()) {
        const long long gap = static_cast<long long>((next->first - at) / period + 1e-9);
        if (gap < take) take = gap;
      }
      if (take == 0) {  // a gap shorter than a clock
        at = next->second;
        continue;
      }
      if (!started) span.first = at, started = true;
      const sc_core::sc_time end = at + take * period;
      mark(at, end);
      clocks -= take;
      at = end;
      span.last = end;
    }
    return span;
  }

  void clear() { busy_.clear(); }

 private:
  // `at`, or the end of the busy run it falls in.
  sc_core::sc_time after_busy(const sc_core::sc_time& at) const {
    auto next = busy_.upper_bound(at);
    if (next == busy_.begin()) return at;
    const auto run = std::prev(next);
    return run->second > at ? run->second : at;
  }

  // Marks [from, to) busy, merged with the runs it touches.
  void mark(sc_core::sc_time from, sc_core::sc_time to) {
    auto it = busy_.lower_bound(from);
    if (it != busy_.begin()) {
      auto before = std::prev(it);
      if (before->second >= from) {
        from = before->first;
        if (before->second > to) to = before->second;
        it = busy_.erase(before);
      }
    }
    while (it != busy_.end() && it->first <= to) {
      if (it->second > to) to = it->second;
      it = busy_.erase(it);
    }
    busy_[from] = to;
  }

  std::map<sc_core::sc_time, sc_core::sc_time> busy_;  // start -> end of each busy run
};

}  // namespace erp::tlm_model
