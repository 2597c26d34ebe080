// The merge unit RTL (or its Yosys netlist) against the golden hw::bartlett_merge, back to
// front over random and real region boundaries (boundary_bench.h).
#include "boundary_bench.h"
#include MODEL_HEADER

namespace {

struct Merged {
  static auto& data(MODEL& m) { return m.merged_TDATA; }
  static auto& valid(MODEL& m) { return m.merged_TVALID; }
  static auto& ready(MODEL& m) { return m.merged_TREADY; }
};

}  // namespace

int main(int argc, char** argv) {
  using namespace erp;
  const rtl::BenchOptions options = rtl::bench_options(argc, argv, BENCH_NAME);
  // bartlett_merge without its optional record of windows.
  auto merge = [](const hw::Rgba16* src, hw::WindowAxis sx, hw::WindowAxis sy, int shift_x,
                  int shift_y, hw::Rgba16* dst, hw::WindowAxis dx, hw::WindowAxis dy,
                  const hw::Formats& f) {
    hw::bartlett_merge(src, sx, sy, shift_x, shift_y, dst, dx, dy, f);
  };
  rtl::BoundaryBench<MODEL, Merged> bench(BENCH_NAME, merge, options);
  return bench.run_all(false);
}
