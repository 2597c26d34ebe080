// The slice store's RTL against its netlist in lock step (slice_store_top.sv): random voxel,
// gradient and request streams, random back-pressure, a reset every kRegion clocks with a new
// direction. Prints the clocks that differ, the samples and gradients compared and the verdict.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "Vslice_store_top.h"

namespace {
constexpr int kClocks = 400000, kRegion = 20000;
constexpr int kWords = (162 + 31) / 32;
}  // namespace

int main() {
  const char* seed_text = std::getenv("ERP_SEED");
  const unsigned long seed = seed_text ? std::strtoul(seed_text, nullptr, 10) : 1;
  std::printf("slice_store lock step: seed %lu (ERP_SEED overrides), %d x %d voxels, P = %d\n",
              seed, LOCKSTEP_NX, LOCKSTEP_NY, LOCKSTEP_P);
  std::mt19937_64 rng(seed);
  Vslice_store_top top;
  top.nx = LOCKSTEP_NX;
  top.ny = LOCKSTEP_NY;
  top.columns = (LOCKSTEP_NX + LOCKSTEP_P - 1) / LOCKSTEP_P;
  top.slices = 6;
  top.phong = 1;
  long differing = 0, samples = 0, gradients = 0;
  // Positions up to the last voxel, where the taps clamp (weight 2^W).
  const std::uint64_t span_x = static_cast<std::uint64_t>(LOCKSTEP_NX) << 12;
  const std::uint64_t span_y = static_cast<std::uint64_t>(LOCKSTEP_NY) << 12;
  for (int clock = 0; clock < kClocks; ++clock) {
    if (clock % kRegion == 0) top.descending = rng() & 1;
    top.rst_n = clock % kRegion > 4;
    // Row windows inside the slice, now and then of no rows.
    const int first = static_cast<int>(rng() % LOCKSTEP_NY);
    const int rows = rng() % 8 == 0 ? 0 : 1 + static_cast<int>(rng() % (LOCKSTEP_NY - first));
    top.window_data = static_cast<std::uint32_t>(rows) << 16 | static_cast<std::uint32_t>(first);
    top.window_valid = rng() & 1;
    top.own_valid = rng() & 1;
    top.left_valid = rng() & 1;
    top.right_valid = rng() & 1;
    top.right_gradients_valid = rng() & 1;
    top.own_data = rng() & 0xfff;
    top.left_data = rng() & 0xfff;
    top.right_data = rng() & 0xfff;
    top.right_gradients_data = rng() & ((1ull << 42) - 1);
    top.gradients_ready = rng() & 1;
    top.samples_ready = rng() % 4 != 0;
    top.requests_data[0] = static_cast<std::uint32_t>(rng() % span_x);
    top.requests_data[1] = static_cast<std::uint32_t>(rng() % span_y);
    top.requests_data[2] = rng() % 64 == 0;  // the slice's end beat
    top.requests_valid = rng() & 1;
    top.clk = 0;
    top.eval();
    bool same = true;
    for (int w = 0; w < kWords; ++w) same = same && top.rtl[w] == top.netlist[w];
    if (!same && ++differing <= 5) {
      std::printf("clock %d: rtl", clock);
      for (int w = kWords - 1; w >= 0; --w) std::printf(" %08x", top.rtl[w]);
      std::printf(", netlist");
      for (int w = kWords - 1; w >= 0; --w) std::printf(" %08x", top.netlist[w]);
      std::printf("\n");
    }
    samples += top.rtl[5] & 1;            // bit 160: a sample beat
    gradients += (top.rtl[4] >> 30) & 1;  // bit 158: a gradient beat
    top.clk = 1;
    top.eval();
  }
  std::printf("%d clocks, %ld samples, %ld gradients, %ld clocks differing: %s\n", kClocks, samples,
              gradients, differing, differing == 0 && samples > 0 ? "PASS" : "FAIL");
  return differing == 0 && samples > 0 ? 0 : 1;
}
