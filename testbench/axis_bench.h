#pragma once
// A bench for one Verilated AXI4-Stream kernel (one input stream, one output stream): drives a
// list of input beats with random TVALID gaps, accepts output beats under random TREADY, and
// compares every output beat bit for bit with the golden kernel's, printing the first
// difference. Waves on request (+trace on the command line, VCD).

#include <verilated.h>
#include <verilated_vcd_c.h>

#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "axis_words.h"
#include "erp_tb.h"

namespace erp::rtl {

template <typename Port>
void write_port(Port& port, const Words& words) {
  if constexpr (std::is_integral_v<Port>) {
    std::uint64_t v = words[0];
    if (sizeof(Port) > 4 && words.size() > 1) v |= std::uint64_t{words[1]} << 32;
    port = static_cast<Port>(v);
  } else {
    for (std::size_t i = 0; i < sizeof(port) / sizeof(port[0]); ++i) {
      port[i] = i < words.size() ? words[i] : 0;
    }
  }
}

template <typename Port>
Words read_port(const Port& port, std::size_t count) {
  Words words(count, 0);
  if constexpr (std::is_integral_v<Port>) {
    const std::uint64_t v = port;
    words[0] = static_cast<std::uint32_t>(v);
    if (count > 1) words[1] = static_cast<std::uint32_t>(v >> 32);
  } else {
    for (std::size_t i = 0; i < count && i < sizeof(port) / sizeof(port[0]); ++i)
      words[i] = port[i];
  }
  return words;
}

struct BenchOptions {
  std::uint64_t seed = 1;
  double valid_probability = 0.7, ready_probability = 0.6;
  bool trace = false;
  std::string trace_path;
};

// The seed as every bench takes it (erp_tb.h: fixed, ERP_SEED replays or draws one); +trace
// for waves; the stall pattern changes every 5000 beats (bursts, full throughput, heavy
// back-pressure).
inline BenchOptions bench_options(int argc, char** argv, const char* name) {
  BenchOptions o;
  o.seed = tb::bench_seed(name);
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "+trace") == 0) o.trace = true;
  }
  o.trace_path = std::string(name) + ".vcd";
  return o;
}

struct BenchResult {
  long long beats = 0, mismatches = 0, cycles = 0;
  double seconds = 0;  // wall time spent simulating (stimulus and golden model excluded)
};

// Adds the wall time of its lifetime to a result.
class SimulationTimer {
 public:
  explicit SimulationTimer(BenchResult& r) : r_(r), start_(std::chrono::steady_clock::now()) {}
  ~SimulationTimer() {
    r_.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  BenchResult& r_;
  std::chrono::steady_clock::time_point start_;
};

// A Verilated model with its clock, reset and optional waves; benches that drive ports
// themselves (control handshakes, several streams) use it directly.
template <typename Model>
struct Harness {
  std::unique_ptr<VerilatedContext> context = std::make_unique<VerilatedContext>();
  std::unique_ptr<Model> model;
  std::unique_ptr<VerilatedVcdC> waves;
  BenchResult result;

  // Every register and memory the RTL does not reset starts random (the models are verilated
  // with --x-initial unique), drawn from the bench's seed, so a pipeline that relies on a zero
  // start fails here rather than on silicon.
  explicit Harness(const BenchOptions& options) {
    if (options.trace) context->traceEverOn(true);
    context->randReset(2);
    context->randSeed(static_cast<int>(options.seed % 2147483646) + 1);  // 0 would mean "any"
    Verilated::threadContextp(context.get());
    model = std::make_unique<Model>(context.get());
    if (options.trace) {
      waves = std::make_unique<VerilatedVcdC>();
      model->trace(waves.get(), 99);
      waves->open(options.trace_path.c_str());
    }
  }
  ~Harness() {
    if (waves) waves->close();
    model->final();
  }
  void tick() {
    model->ap_clk = 1;
    model->eval();
    if (waves) waves->dump(context->time());
    context->timeInc(1);
    model->ap_clk = 0;
    model->eval();
    if (waves) waves->dump(context->time());
    context->timeInc(1);
    ++result.cycles;
  }
  void reset() {
    model->ap_rst_n = 0;
    for (int i = 0; i < 4; ++i) tick();
    model->ap_rst_n = 1;
  }
};

// `Ports` names the model's stream ports: in_data/in_valid/in_ready, out_data/out_valid/
// out_ready as static accessors.
// `setup` (optional) runs after reset, before the stream, with a clock tick callback: table
// loads and register writes.
template <typename Model, typename Ports>
BenchResult run_stream(
    const char* name, const std::vector<Words>& inputs, const std::vector<Words>& expected,
    std::size_t out_words, const BenchOptions& options,
    const std::function<void(Model&, const std::function<void()>&)>& setup = {}) {
  Harness<Model> h(options);
  Model* model = h.model.get();
  BenchResult& r = h.result;
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> coin(0, 1);
  const std::function<void()> tick = [&h] { h.tick(); };
  Ports::in_valid(*model) = 0;
  Ports::out_ready(*model) = 0;
  h.reset();
  if (setup) setup(*model, tick);

  const auto start = std::chrono::steady_clock::now();  // simulation time only
  std::size_t sent = 0, received = 0;
  double p_valid = options.valid_probability, p_ready = options.ready_probability;
  const long long limit = 40ll * static_cast<long long>(inputs.size()) + 1000;
  while (received < expected.size() && r.cycles < limit) {
    if (received % 5000 == 0) {  // a new stall regime now and then
      const int regime = static_cast<int>(coin(rng) * 4);
      p_valid = regime == 0 ? 1.0 : (regime == 1 ? 0.2 : options.valid_probability);
      p_ready = regime == 2 ? 1.0 : (regime == 3 ? 0.15 : options.ready_probability);
    }
    const bool offer = sent < inputs.size() && coin(rng) < p_valid;
    Ports::in_valid(*model) = offer ? 1 : 0;
    if (offer) write_port(Ports::in_data(*model), inputs[sent]);
    Ports::out_ready(*model) = coin(rng) < p_ready ? 1 : 0;
    model->ap_clk = 0;
    model->eval();
    const bool in_fire = offer && Ports::in_ready(*model);
    const bool out_fire = Ports::out_valid(*model) && Ports::out_ready(*model);
    if (out_fire) {
      const Words got = read_port(Ports::out_data(*model), out_words);
      Words want = expected[received];
      want.resize(out_words, 0);
      ++r.beats;
      if (got != want) {
        if (r.mismatches == 0) {
          std::printf("%s: first mismatch at output beat %zu: got", name, received);
          for (auto w : got) std::printf(" %08x", w);
          std::printf(", expected");
          for (auto w : want) std::printf(" %08x", w);
          std::printf("\n");
        }
        ++r.mismatches;
      }
      ++received;
    }
    if (in_fire) ++sent;
    tick();
  }
  if (received < expected.size()) {
    std::printf("%s: only %zu of %zu beats came out in %lld cycles\n", name, received,
                expected.size(), r.cycles);
    r.mismatches += static_cast<long long>(expected.size() - received);
  }
  // Nothing more may come out: a duplicated beat would show here.
  Ports::in_valid(*model) = 0;
  Ports::out_ready(*model) = 1;
  for (int i = 0; i < 8; ++i) {
    model->ap_clk = 0;
    model->eval();
    if (Ports::out_valid(*model)) {
      std::printf("%s: an extra output beat after the last one\n", name);
      ++r.mismatches;
    }
    tick();
  }
  r.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

inline int verdict(const char* name, const BenchResult& r) {
  std::printf("%s: %lld beats in %lld cycles (%.2f M cycles/s), %lld mismatches: %s\n", name,
              r.beats, r.cycles, r.seconds > 0 ? r.cycles / r.seconds / 1e6 : 0.0, r.mismatches,
              r.mismatches == 0 && r.beats > 0 ? "PASS" : "FAIL");
  return r.mismatches == 0 && r.beats > 0 ? 0 : 1;
}

}  // namespace erp::rtl
