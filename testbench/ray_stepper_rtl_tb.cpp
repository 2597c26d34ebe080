// The ray stepper RTL against the golden stepper: random regions (eyes near and far, inside
// and beside the volume, both processing directions) under random TREADY stalls.
#include <cmath>
#include <memory>

#include "axis_bench.h"
#include "hls/ray_stepper/ray_stepper.h"
#include MODEL_HEADER

int main(int argc, char** argv) {
  using namespace erp;
  const char* name = BENCH_NAME;
  const rtl::BenchOptions options = rtl::bench_options(argc, argv, name);
  const hw::Formats& f = hw::kDefaultFormats;
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> coin(0, 1);
  auto real = [&](double lo, double hi) { return lo + (hi - lo) * coin(rng); };
  auto context = std::make_unique<VerilatedContext>();
  if (options.trace) context->traceEverOn(true);
  auto m = std::make_unique<MODEL>(context.get());
  std::unique_ptr<VerilatedVcdC> waves;
  if (options.trace) {
    waves = std::make_unique<VerilatedVcdC>();
    m->trace(waves.get(), 99);
    waves->open(options.trace_path.c_str());
  }
  rtl::BenchResult r;
  auto tick = [&] {
    m->ap_clk = 1;
    m->eval();
    if (waves) waves->dump(context->time());
    context->timeInc(1);
    m->ap_clk = 0;
    m->eval();
    if (waves) waves->dump(context->time());
    context->timeInc(1);
    ++r.cycles;
  };
  m->ap_rst_n = 0;
  m->ap_start = 0;
  m->positions_TREADY = 0;
  for (int i = 0; i < 4; ++i) tick();
  m->ap_rst_n = 1;
  auto fixed = [&](double x) { return std::llround(std::ldexp(x, f.position_frac_bits)); };
  for (int trial = 0; r.beats < 150000 && r.mismatches == 0; ++trial) {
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
    const int first_slice = direction < 0 ? slices - 1 : 0;
    const double from_eye = offset + first_ray - eye;
    hw::AxisRegisters regs;
    regs.first_position = fixed(eye + from_eye * (first_slice + e) / depth);
    regs.first_spacing = fixed((first_slice + e) / depth);
    regs.position_step = fixed(direction * from_eye / depth);
    regs.spacing_step = fixed(direction / depth);
    regs.rays = rays;
    regs.voxels = voxels;
    hls::stream<hw::AxisPosition> golden("positions");
    hw::ray_stepper(regs, slices, golden);

    rtl::SimulationTimer timer(r);
    m->first_position = static_cast<std::uint64_t>(regs.first_position);
    m->first_spacing = static_cast<std::uint64_t>(regs.first_spacing);
    m->position_step = static_cast<std::uint64_t>(regs.position_step);
    m->spacing_step = static_cast<std::uint64_t>(regs.spacing_step);
    m->rays = static_cast<std::uint32_t>(rays);
    m->voxels = static_cast<std::uint32_t>(voxels);
    m->slices = static_cast<std::uint32_t>(slices);
    m->ap_start = 1;
    tick();
    m->ap_start = 0;
    const double p_ready = 0.2 + 0.8 * coin(rng);
    const long long expected = static_cast<long long>(rays) * slices;
    long long received = 0;
    const long long limit = r.cycles + 20 * expected + 100;
    while (received < expected && r.cycles < limit) {
      m->positions_TREADY = coin(rng) < p_ready;
      m->eval();
      if (m->positions_TVALID && m->positions_TREADY) {
        const hw::AxisPosition want = golden.read();
        const std::int32_t weighted = static_cast<std::int32_t>(m->positions_TDATA & 0xffffffffu);
        const bool inside = (m->positions_TDATA >> 32) & 1;
        ++r.beats;
        if (weighted != want.weighted || inside != want.in_volume) {
          if (r.mismatches == 0) {
            std::printf("%s: first mismatch, trial %d position %lld: got %d/%d expected %d/%d\n",
                        name, trial, received, weighted, inside, want.weighted, want.in_volume);
          }
          ++r.mismatches;
        }
        ++received;
      }
      tick();
    }
    if (received != expected) {
      std::printf("%s: trial %d gave %lld of %lld positions\n", name, trial, received, expected);
      ++r.mismatches;
    }
    m->positions_TREADY = 1;
    for (int i = 0; i < 3; ++i) {
      m->eval();
      if (m->positions_TVALID) {
        std::printf("%s: an extra position after trial %d\n", name, trial);
        ++r.mismatches;
      }
      tick();
    }
  }
  if (waves) waves->close();
  m->final();
  return rtl::verdict(name, r);
}
