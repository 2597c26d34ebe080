#pragma once
// The channels between the structural model's processes. Each process runs on its own clock,
// ahead of the SystemC kernel (loose timing, a quantum keeper per process); what a channel
// carries is stamped with the simulated times its first and last beat are available, so a
// consumer can start on the first beat of a burst, cannot finish before its last, and a
// pipeline's overlap comes out of the stamps rather than a formula. Blocking (a full FIFO, an
// empty one) orders the processes; the stamps carry the time: a full FIFO delays its writer to
// the time its reader freed a slot.

// <tlm.h> first: the quantum keeper needs SystemC declared.
#include <tlm.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include <algorithm>
#include <deque>
#include <functional>
#include <map>
#include <string>
#include <systemc>
#include <utility>

namespace erp::tlm_model {

using sc_core::sc_time;

// When a burst's first and last beat are available.
struct Stamp {
  sc_time first, last;
  Stamp delayed(const sc_time& d) const { return {first + d, last + d}; }
};

// A process's clock: the kernel time plus its quantum keeper's local offset.
inline sc_time clock_of(const tlm_utils::tlm_quantumkeeper& qk) {
  return sc_core::sc_time_stamp() + qk.get_local_time();
}
// Moves a process's clock forward to `t` (never back).
inline void advance_to(tlm_utils::tlm_quantumkeeper& qk, const sc_time& t) {
  const sc_time now = clock_of(qk);
  if (t > now) qk.inc(t - now);
}

// Before a process waits for another: its clock handed to the kernel first (the quantum keeper's
// sync), and only then, if what it waits for has still not happened, the wait for the event,
// so a notification during the sync is not lost.
inline bool sync_first(tlm_utils::tlm_quantumkeeper& qk) {
  if (qk.get_local_time() == sc_core::SC_ZERO_TIME) return false;
  qk.sync();
  return true;
}

// A bounded FIFO of bursts between two processes: `capacity` entries, its high-water mark kept.
template <typename T>
class TimedFifo {
 public:
  // `bits_of`, when given, measures an entry, so the FIFO's high-water mark is also in bits.
  TimedFifo(std::string name, int capacity, std::function<long long(const T&)> bits_of = {})
      : name_(std::move(name)), capacity_(capacity), bits_of_(bits_of) {
    for (int i = 0; i < capacity_; ++i) free_at_.push_back(sc_core::SC_ZERO_TIME);
  }

  // Enters a burst stamped by its producer. Blocks (in simulation order) while the FIFO is full;
  // returns how long the producer was held back: the time from the burst's first beat to the
  // slot its consumer freed, if later.
  sc_time put(T item, Stamp stamp, tlm_utils::tlm_quantumkeeper& qk) {
    while (static_cast<int>(entries_.size()) >= capacity_) {
      if (sync_first(qk)) continue;
      sc_core::wait(taken_);
    }
    const sc_time slot = free_at_.front();
    free_at_.pop_front();
    const sc_time held = slot > stamp.first ? slot - stamp.first : sc_core::SC_ZERO_TIME;
    const long long bits = bits_of_ ? bits_of_(item) : 0;
    entries_.push_back({std::move(item), stamp.delayed(held), bits});
    bits_ += bits;
    high_water_ = std::max(high_water_, static_cast<int>(entries_.size()));
    high_water_bits_ = std::max(high_water_bits_, bits_);
    added_.notify(sc_core::SC_ZERO_TIME);
    return held;
  }

  // Blocks while full; the time the slot the next put will use became free.
  sc_time wait_slot(tlm_utils::tlm_quantumkeeper& qk) {
    while (static_cast<int>(entries_.size()) >= capacity_) {
      if (sync_first(qk)) continue;
      sc_core::wait(taken_);
    }
    return free_at_.front();
  }

  // Takes the oldest burst; blocks while empty. The consumer's clock moves to the burst's first
  // beat if that is later; the slot frees at that time.
  T get(Stamp& stamp, tlm_utils::tlm_quantumkeeper& qk) {
    while (entries_.empty()) {
      if (sync_first(qk)) continue;
      sc_core::wait(added_);
    }
    Entry e = std::move(entries_.front());
    entries_.pop_front();
    bits_ -= e.bits;
    advance_to(qk, e.stamp.first);
    free_at_.push_back(clock_of(qk));
    taken_.notify(sc_core::SC_ZERO_TIME);
    stamp = e.stamp;
    return std::move(e.item);
  }

  // For a cycle-driven consumer that polls instead of blocking.
  bool empty() const { return entries_.empty(); }
  int capacity() const { return capacity_; }
  int high_water() const { return high_water_; }
  long long high_water_bits() const { return high_water_bits_; }
  void reset_high_water() { high_water_ = 0, high_water_bits_ = 0; }
  const std::string& name() const { return name_; }

 private:
  struct Entry {
    T item;
    Stamp stamp;
    long long bits;
  };
  std::string name_;
  int capacity_;
  std::function<long long(const T&)> bits_of_;
  long long bits_ = 0, high_water_bits_ = 0;
  std::deque<Entry> entries_;
  std::deque<sc_time> free_at_;  // when each free slot became free
  int high_water_ = 0;
  sc_core::sc_event added_, taken_;
};

// Messages keyed by (sequence, sender), for a receiver that knows which it expects: the ring's
// deliveries to one PE. It holds at most `capacity` messages, its high-water mark kept; going
// past the capacity, or a second message under a key still held, is a model error.
template <typename T>
class Mailbox {
 public:
  Mailbox(std::string name, int capacity) : name_(std::move(name)), capacity_(capacity) {}

  void deliver(long long sequence, int sender, T item, Stamp stamp) {
    const auto key = std::make_pair(sequence, sender);
    if (box_.count(key)) {
      SC_REPORT_FATAL("erp/mailbox", (name_ + ": a second message (" + std::to_string(sequence) +
                                      ", from " + std::to_string(sender) +
                                      ") before the first "
                                      "was taken")
                                         .c_str());
    }
    if (static_cast<int>(box_.size()) >= capacity_) {
      SC_REPORT_FATAL(
          "erp/mailbox",
          (name_ + ": over its capacity of " + std::to_string(capacity_) + " messages").c_str());
    }
    box_.emplace(key, std::make_pair(std::move(item), stamp));
    high_water_ = std::max(high_water_, static_cast<int>(box_.size()));
    arrived_.notify(sc_core::SC_ZERO_TIME);
  }
  // Blocks until (sequence, sender) has arrived.
  T take(long long sequence, int sender, Stamp& stamp, tlm_utils::tlm_quantumkeeper& qk) {
    auto it = box_.end();
    while ((it = box_.find({sequence, sender})) == box_.end()) {
      if (sync_first(qk)) continue;
      sc_core::wait(arrived_);
    }
    stamp = it->second.second;
    T item = std::move(it->second.first);
    box_.erase(it);
    return item;
  }
  bool empty() const { return box_.empty(); }
  int capacity() const { return capacity_; }
  int high_water() const { return high_water_; }
  void reset_high_water() { high_water_ = static_cast<int>(box_.size()); }

 private:
  std::string name_;
  int capacity_;
  int high_water_ = 0;
  std::map<std::pair<long long, int>, std::pair<T, Stamp>> box_;
  sc_core::sc_event arrived_;
};

// A one-shot time published by one process and awaited by others (a slice's banks ready, a
// PE done): the awaiting clock moves to it.
class TimedSignal {
 public:
  void publish(long long key, const sc_time& t) {
    times_[key] = t;
    published_.notify(sc_core::SC_ZERO_TIME);
  }
  sc_time await(long long key, tlm_utils::tlm_quantumkeeper& qk) {
    auto it = times_.end();
    while ((it = times_.find(key)) == times_.end()) {
      if (sync_first(qk)) continue;
      sc_core::wait(published_);
    }
    return it->second;
  }
  void forget_before(long long key) { times_.erase(times_.begin(), times_.lower_bound(key)); }
  void clear() { times_.clear(); }

 private:
  std::map<long long, sc_time> times_;
  sc_core::sc_event published_;
};

}  // namespace erp::tlm_model
