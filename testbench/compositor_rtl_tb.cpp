// The compositor RTL (or its Yosys netlist) against hw::composite_b2f: random, transparent,
// opaque and saturating beats under random TVALID/TREADY stalls.
#include "axis_bench.h"
#include "hls/compositor/compositor.h"
#include "recorded_frames.h"
#include MODEL_HEADER

namespace {

struct Ports {
  static auto& in_data(MODEL& m) { return m.beats_TDATA; }
  static auto& in_valid(MODEL& m) { return m.beats_TVALID; }
  static auto& in_ready(MODEL& m) { return m.beats_TREADY; }
  static auto& out_data(MODEL& m) { return m.rays_TDATA; }
  static auto& out_valid(MODEL& m) { return m.rays_TVALID; }
  static auto& out_ready(MODEL& m) { return m.rays_TREADY; }
};

}  // namespace

int main(int argc, char** argv) {
  using namespace erp;
  const char* name = BENCH_NAME;
  const rtl::BenchOptions options = rtl::bench_options(argc, argv, name);
  const hw::Formats& f = hw::kDefaultFormats;
  const int F = f.accum_bits;
  const std::uint32_t max = (1u << F) - 1;
  std::mt19937_64 rng(options.seed);
  auto value = [&](int kind) -> std::uint32_t {
    return kind == 0 ? 0 : (kind == 1 ? max : static_cast<std::uint32_t>(rng() % (max + 1)));
  };
  auto rgba = [&] {
    const int kind = static_cast<int>(rng() % 4);
    return hw::Rgba16{value(kind ? 2 : 0), value(kind ? 2 : 0), value(kind ? 2 : 0), value(kind)};
  };
  std::vector<rtl::Words> inputs, expected;
  const int beats = 120000;
  for (int i = 0; i < beats; ++i) {
    const hw::Rgba16 sample = rgba(), partial = rgba();
    inputs.push_back(rtl::pack_compositor_beat({sample, partial}, F));
    expected.push_back(rtl::pack_rgba(hw::composite_b2f(partial, sample, f), F));
  }
  auto r = rtl::run_stream<MODEL, Ports>(name, inputs, expected, (4 * F + 31) / 32, options);
  // Then the beats of real frames.
  for (const auto& frame : rtl::recorded_frames()) {
    std::vector<rtl::Words> in, out;
    for (const auto& b : frame.record.compositor_in) in.push_back(rtl::pack_compositor_beat(b, F));
    for (const auto& c : frame.record.compositor_out) out.push_back(rtl::pack_rgba(c, F));
    const auto replay = rtl::run_stream<MODEL, Ports>(name, in, out, (4 * F + 31) / 32, options);
    std::printf("%s: replay of %s: %lld beats, %lld mismatches\n", name, frame.name.c_str(),
                replay.beats, replay.mismatches);
    r.beats += replay.beats, r.cycles += replay.cycles, r.mismatches += replay.mismatches;
    r.seconds += replay.seconds;
  }
  return rtl::verdict(name, r);
}
