#pragma once
// Transactors between the pipeline's bursts and a Verilated SystemC kernel's pins. A Source
// offers a burst's beats on an AXI4-Stream slave port (TDATA/TVALID, watching TREADY), a Sink
// takes beats off a master port; a Lane is one kernel instance with its own gated ap_clk, so a
// kernel with no work costs no simulation time. clock_lanes() runs several lanes side by side:
// inputs change half a period before the rising edge and handshakes are sampled just before
// it, so what the transactor counts as transferred is what the RTL registered.

#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <systemc>
#include <type_traits>
#include <vector>

#include "testbench/axis_words.h"

namespace erp::cosim {

using rtl::Words;

// Verilator maps 1-bit ports to bool, up to 32 bits to uint32_t, up to 64 to uint64_t and wider
// ones to sc_bv<N>: the signal type of a port of `Bits` bits, and conversions to and from words.
template <int Bits>
using PortType = std::conditional_t<
    Bits == 1, bool,
    std::conditional_t<Bits <= 32, std::uint32_t,
                       std::conditional_t<Bits <= 64, std::uint64_t, sc_dt::sc_bv<Bits>>>>;
template <typename T>
struct PortValue {
  static T from(const Words& w) {
    std::uint64_t v = w.empty() ? 0 : w[0];
    if constexpr (sizeof(T) > 4) v |= w.size() > 1 ? std::uint64_t{w[1]} << 32 : 0;
    return static_cast<T>(v);
  }
  static Words to(const T& v) {
    if constexpr (sizeof(T) > 4) {
      return {static_cast<std::uint32_t>(v), static_cast<std::uint32_t>(std::uint64_t{v} >> 32)};
    } else {
      return {static_cast<std::uint32_t>(v)};
    }
  }
};
template <int N>
struct PortValue<sc_dt::sc_bv<N>> {
  static sc_dt::sc_bv<N> from(const Words& w) {
    sc_dt::sc_bv<N> v;
    for (int i = 0; i < (N + 31) / 32; ++i) {
      v.set_word(i, static_cast<std::size_t>(i) < w.size() ? w[i] : 0);
    }
    return v;
  }
  static Words to(const sc_dt::sc_bv<N>& v) {
    Words w((N + 31) / 32);
    for (int i = 0; i < (N + 31) / 32; ++i) w[i] = v.get_word(i);
    return w;
  }
};

// Random back-pressure for the transactors ("Pacer"): each cycle a source offers a new beat and
// a sink is ready with probability `rate`; 1 drives the pins at full rate.
class Pacer {
 public:
  Pacer(double rate, std::uint64_t seed) : rate_(rate), rng_(seed) {}
  bool go() { return rate_ >= 1 || coin_(rng_) < rate_; }

 private:
  double rate_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> coin_{0, 1};
};

// The handshake pins of one AXI4-Stream port (TDATA is typed, in the subclasses).
class StreamPins {
 public:
  explicit StreamPins(const std::string& name)
      : valid((name + "_TVALID").c_str()), ready((name + "_TREADY").c_str()) {}
  virtual ~StreamPins() = default;
  void trace(sc_core::sc_trace_file* f) const {
    sc_core::sc_trace(f, valid, valid.name());
    sc_core::sc_trace(f, ready, ready.name());
    trace_data(f);
  }
  sc_core::sc_signal<bool> valid, ready;
  Pacer* pacer = nullptr;

 protected:
  virtual void trace_data(sc_core::sc_trace_file* f) const = 0;
};

// Feeds beats into a kernel's slave stream port. A beat once offered stays offered until it is
// taken, as AXI4-Stream requires.
class Source : public StreamPins {
 public:
  using StreamPins::StreamPins;
  void load(std::vector<Words> beats) {
    beats_ = std::move(beats);
    next_ = 0;
  }
  bool drained() const { return next_ == beats_.size(); }
  void drive() {
    if (!offering_) offering_ = next_ < beats_.size() && (!pacer || pacer->go());
    valid.write(offering_);
    if (offering_) write_data(beats_[next_]);
  }
  void edge() {
    if (offering_ && ready.read()) {
      ++next_;
      offering_ = false;
    }
  }

 protected:
  virtual void write_data(const Words& w) = 0;

 private:
  std::vector<Words> beats_;
  std::size_t next_ = 0;
  bool offering_ = false;
};

template <typename Data>
class TypedSource : public Source {
 public:
  explicit TypedSource(const std::string& name) : Source(name), data((name + "_TDATA").c_str()) {}
  sc_core::sc_signal<Data> data;

 private:
  void trace_data(sc_core::sc_trace_file* f) const override {
    sc_core::sc_trace(f, data, data.name());
  }
  void write_data(const Words& w) override { data.write(PortValue<Data>::from(w)); }
};

// Takes beats off a kernel's master stream port.
class Sink : public StreamPins {
 public:
  using StreamPins::StreamPins;
  void expect(std::size_t count) {
    beats.clear();
    beats.reserve(count);
    expected_ = count;
  }
  bool complete() const { return beats.size() >= expected_; }
  std::size_t expected() const { return expected_; }
  void drive() {
    accepting_ = !pacer || pacer->go();
    ready.write(accepting_);
  }
  void edge() {
    if (accepting_ && valid.read()) {
      if (beats.size() >= expected_) {
        throw std::runtime_error("RTL " + std::string(valid.name()) +
                                 ": a beat more than expected");
      }
      beats.push_back(read_data());
    }
  }
  std::vector<Words> beats;

 protected:
  virtual Words read_data() const = 0;

 private:
  std::size_t expected_ = 0;
  bool accepting_ = false;
};

template <typename Data>
class TypedSink : public Sink {
 public:
  explicit TypedSink(const std::string& name) : Sink(name), data((name + "_TDATA").c_str()) {}
  sc_core::sc_signal<Data> data;

 private:
  void trace_data(sc_core::sc_trace_file* f) const override {
    sc_core::sc_trace(f, data, data.name());
  }
  Words read_data() const override { return PortValue<Data>::to(data.read()); }
};

// One kernel instance behind its own clock and reset.
class Lane {
 public:
  explicit Lane(const std::string& name)
      : name_(name), clock((name + "_ap_clk").c_str()), reset_n((name + "_ap_rst_n").c_str()) {}
  virtual ~Lane() = default;
  const std::string& name() const { return name_; }
  // Inputs for the coming rising edge.
  virtual void drive() = 0;
  // Handshakes as the edge registers them.
  virtual void edge() = 0;
  virtual bool finished() const = 0;
  // Beats the current burst moves, to bound a hung kernel.
  virtual std::size_t burst_beats() const = 0;
  // Idle inputs while in reset.
  virtual void drive_idle() = 0;
  // Random back-pressure on every stream port of the instance.
  virtual void pace(Pacer* pacer) = 0;
  // The clock, reset and stream pins into a VCD trace.
  virtual void trace(sc_core::sc_trace_file* f) const {
    sc_core::sc_trace(f, clock, clock.name());
    sc_core::sc_trace(f, reset_n, reset_n.name());
  }

  bool in_reset = true;  // held in reset until first clocked

 private:
  std::string name_;

 public:
  sc_core::sc_signal<bool> clock, reset_n;
};

// Clocks the lanes side by side until each has finished its burst (a lane in reset gets four
// reset cycles first, not counted); returns the cycles the burst took. A kernel that stops
// responding is an error, not a hang.
long long clock_lanes(const std::vector<Lane*>& lanes, const sc_core::sc_time& period);

}  // namespace erp::cosim
