// The ray stepper RTL against the golden stepper: random regions (eyes near and far, inside
// and beside the volume, both processing directions) under random TREADY stalls; then every
// region axis of real frames.
#include <cmath>

#include "axis_bench.h"
#include "hls/ray_stepper/ray_stepper.h"
#include "host/registers.h"
#include "recorded_frames.h"
#include MODEL_HEADER

namespace {

using namespace erp;

// Steps one region axis and compares every position with the golden stepper's.
bool run_region(rtl::Harness<MODEL>& h, std::mt19937_64& rng, const char* name,
                const hw::AxisRegisters& regs, int slices) {
  std::uniform_real_distribution<double> coin(0, 1);
  hls::stream<hw::AxisPosition> golden("positions");
  hw::ray_stepper(regs.first_position, regs.first_spacing, regs.position_step, regs.spacing_step,
                  regs.rays, regs.voxels, slices, golden);
  MODEL& m = *h.model;
  rtl::BenchResult& r = h.result;
  rtl::SimulationTimer timer(r);
  m.first_position = static_cast<std::uint64_t>(regs.first_position);
  m.first_spacing = static_cast<std::uint64_t>(regs.first_spacing);
  m.position_step = static_cast<std::uint64_t>(regs.position_step);
  m.spacing_step = static_cast<std::uint64_t>(regs.spacing_step);
  m.rays = static_cast<std::uint32_t>(regs.rays);
  m.voxels = static_cast<std::uint32_t>(regs.voxels);
  m.slices = static_cast<std::uint32_t>(slices);
  m.ap_start = 1;
  h.tick();
  m.ap_start = 0;
  const double p_ready = 0.2 + 0.8 * coin(rng);
  const long long expected = static_cast<long long>(regs.rays) * slices;
  long long received = 0;
  const long long limit = r.cycles + 20 * expected + 100;
  while (received < expected && r.cycles < limit) {
    m.positions_TREADY = coin(rng) < p_ready;
    m.eval();
    if (m.positions_TVALID && m.positions_TREADY) {
      const hw::AxisPosition want = golden.read();
      const hw::AxisPosition got = rtl::unpack_position(rtl::read_port(m.positions_TDATA, 2));
      const std::int32_t weighted = got.weighted;
      const bool inside = got.in_volume;
      ++r.beats;
      if (weighted != want.weighted || inside != want.in_volume) {
        if (r.mismatches == 0) {
          std::printf("%s: first mismatch at position %lld: got %d/%d expected %d/%d\n", name,
                      received, weighted, inside, want.weighted, want.in_volume);
        }
        ++r.mismatches;
      }
      ++received;
    }
    h.tick();
  }
  bool ok = received == expected;
  if (!ok) std::printf("%s: %lld of %lld positions came out\n", name, received, expected);
  m.positions_TREADY = 1;
  for (int i = 0; i < 3; ++i) {
    m.eval();
    if (m.positions_TVALID) {
      std::printf("%s: an extra position after the last\n", name);
      ok = false;
    }
    h.tick();
  }
  if (!ok) ++r.mismatches;
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  const char* name = BENCH_NAME;
  const rtl::BenchOptions options = rtl::bench_options(argc, argv, name);
  const hw::Formats& f = hw::kDefaultFormats;
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> coin(0, 1);
  auto real = [&](double lo, double hi) { return lo + (hi - lo) * coin(rng); };
  rtl::Harness<MODEL> h(options);
  h.model->ap_start = 0;
  h.model->positions_TREADY = 0;
  h.reset();
  bool ok = true;
  for (int trial = 0; ok && h.result.beats < 150000; ++trial) {
    const int voxels = 8 + static_cast<int>(rng() % 505);
    const double eye = real(-2.0 * voxels, 3.0 * voxels);
    const double e =
        trial % 4 == 0 ? 1.0 + static_cast<double>(rng() % 64) : real(0.01, 2.0 * voxels);
    const double depth = e * std::ldexp(1.0, 1 + static_cast<int>(rng() % 9));
    const double offset = trial % 3 == 0 ? 0.0 : real(0, 0.5);
    const int first_ray = static_cast<int>(rng() % (4 * voxels)) - 3 * voxels;
    const int rays = 1 + static_cast<int>(rng() % (2 * voxels));
    const int slices = 1 + static_cast<int>(rng() % 24);
    const int direction = trial % 2 == 0 ? -1 : 1;
    const Lattice lattice{offset, first_ray, first_ray + rays - 1};
    const hw::AxisRegisters regs =
        host::axis_registers(eye, lattice, e, depth, direction < 0 ? slices - 1 : 0, direction,
                             voxels, f.position_frac_bits);
    ok = run_region(h, rng, name, regs, slices);
  }
  for (const auto& frame : rtl::recorded_frames()) {
    const long long before = h.result.beats, wrong = h.result.mismatches;
    for (const auto& s : frame.record.steppers) {
      if (ok && s.slices > 0) ok = run_region(h, rng, name, s.regs, s.slices);
    }
    std::printf("%s: replay of %s: %lld beats, %lld mismatches\n", name, frame.name.c_str(),
                h.result.beats - before, h.result.mismatches - wrong);
  }
  return rtl::verdict(name, h.result);
}
