// The split unit RTL (or its Yosys netlist) against the golden hw::bilinear_split, front to
// back over random and real region boundaries (boundary_bench.h).
#include "boundary_bench.h"
#include MODEL_HEADER

namespace {

struct Split {
  static auto& data(MODEL& m) { return m.split_TDATA; }
  static auto& valid(MODEL& m) { return m.split_TVALID; }
  static auto& ready(MODEL& m) { return m.split_TREADY; }
};

}  // namespace

int main(int argc, char** argv) {
  using namespace erp;
  const rtl::BenchOptions options = rtl::bench_options(argc, argv, BENCH_NAME);
  rtl::BoundaryBench<MODEL, Split> bench(BENCH_NAME, hw::bilinear_split, options);
  return bench.run_all(true);
}
