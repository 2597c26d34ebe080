// The sample gate RTL (or its Yosys netlist) against hw::sample_kept: random colours (zero, a
// single channel, random) and opacities at and around the termination threshold, back to
// front and front to back, with the registers changed between runs, under random stalls.
#include "axis_bench.h"
#include MODEL_HEADER

namespace {

struct Ports {
  static auto& in_data(MODEL& m) { return m.beats_TDATA; }
  static auto& in_valid(MODEL& m) { return m.beats_TVALID; }
  static auto& in_ready(MODEL& m) { return m.beats_TREADY; }
  static auto& out_data(MODEL& m) { return m.colours_TDATA; }
  static auto& out_valid(MODEL& m) { return m.colours_TVALID; }
  static auto& out_ready(MODEL& m) { return m.colours_TREADY; }
};

}  // namespace

int main(int argc, char** argv) {
  using namespace erp;
  const char* name = BENCH_NAME;
  rtl::BenchOptions options = rtl::bench_options(argc, argv, name);
  const hw::Formats& f = hw::kDefaultFormats;
  const int F = f.accum_bits;
  const std::uint32_t max = (1u << F) - 1;
  std::mt19937_64 rng(options.seed);
  rtl::BenchResult total;
  for (int run = 0; run < 8; ++run) {
    const bool f2b = run % 2 == 1;
    // The default 0.99 threshold, full opacity, none, and random ones.
    const std::uint32_t thresholds[4] = {static_cast<std::uint32_t>(0.99 * max), max, 0,
                                         static_cast<std::uint32_t>(rng() % (max + 1))};
    const std::uint32_t threshold = thresholds[run / 2];
    std::vector<rtl::Words> inputs, expected;
    for (int i = 0; i < 25000; ++i) {
      hw::GateBeat b;
      const int kind = static_cast<int>(rng() % 3);
      std::uint32_t* channel[4] = {&b.colour.r, &b.colour.g, &b.colour.b, &b.colour.a};
      for (int c = 0; c < 4; ++c) {
        *channel[c] = kind == 0   ? 0
                      : kind == 1 ? (c == i % 4 ? 1u : 0u)
                                  : static_cast<std::uint32_t>(rng() % (max + 1));
      }
      auto near = [&] {
        const long long v =
            static_cast<long long>(threshold) + static_cast<long long>(rng() % 7) - 3;
        return static_cast<std::uint32_t>(std::clamp<long long>(v, 0, max));
      };
      b.in_front = i % 3 == 0 ? near() : static_cast<std::uint32_t>(rng() % (max + 1));
      b.own = i % 3 == 1 ? near() : static_cast<std::uint32_t>(rng() % (max + 1));
      inputs.push_back(rtl::pack_gate_beat(b, F));
      expected.push_back(
          rtl::pack_gated_colour({b.colour, hw::sample_kept(b, f2b, threshold, f)}, F));
    }
    options.seed = rng();
    const auto r =
        rtl::run_stream<MODEL, Ports>(name, inputs, expected, (4 * F + 1 + 31) / 32, options,
                                      [&](MODEL& m, const std::function<void()>& tick) {
                                        m.front_to_back = f2b;
                                        m.termination_opacity = threshold;
                                        tick();
                                      });
    std::printf("%s: %s, threshold %u: %lld beats, %lld mismatches\n", name, f2b ? "f2b" : "b2f",
                threshold, r.beats, r.mismatches);
    total.beats += r.beats, total.cycles += r.cycles, total.mismatches += r.mismatches;
    total.seconds += r.seconds;
  }
  return rtl::verdict(name, total);
}
