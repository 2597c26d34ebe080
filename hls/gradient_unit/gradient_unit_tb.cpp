// Gradient unit C simulation: random neighbourhoods (flat, full-scale steps, random, every
// border combination) through the top, against the difference computed in 64 bits from its
// definition: (after - before), doubled where the axis is at a border.
#include "erp_tb.h"
#include "gradient_unit.h"

using namespace erp::hw;

int main() {
  erp::tb::Bench bench("gradient_unit");
  const Formats& f = kDefaultFormats;
  const int max = (1 << f.voxel_bits) - 1;
  hls::stream<GradientNeighbours> in("neighbours");
  hls::stream<VoxelGradient> out("gradients");
  const int count = 200000;
  std::vector<GradientNeighbours> sent;
  for (int i = 0; i < count; ++i) {
    GradientNeighbours n;
    const int kind = static_cast<int>(bench.uniform(0, 3));
    for (int a = 0; a < 3; ++a) {
      auto value = [&] {
        return static_cast<std::uint16_t>(kind == 0   ? 0
                                          : kind == 1 ? (bench.uniform(0, 1) ? max : 0)
                                                      : bench.uniform(0, max));
      };
      n.before[a] = value();
      n.after[a] = value();
      n.border[a] = (i >> a) & 1;
    }
    in.write(n);
    sent.push_back(n);
  }
  for (int i = 0; i < count; ++i) gradient_unit(in, out);
  bench.check(out.size() == sent.size(), "one gradient per neighbourhood");
  for (const GradientNeighbours& n : sent) {
    if (out.empty()) break;
    const VoxelGradient got = out.read();
    for (int a = 0; a < 3; ++a) {
      const long long want =
          (n.border[a] ? 2LL : 1LL) * (static_cast<long long>(n.after[a]) - n.before[a]);
      bench.check(got.g[a] == want, "axis " + std::to_string(a) + ": got " +
                                        std::to_string(got.g[a]) + " expected " +
                                        std::to_string(want));
    }
  }
  return bench.finish();
}
