// Sample gate C simulation: random colours (zero, one channel set, random), opacities around
// the termination threshold, both orders, through the top, against the test written from its
// definition: keep unless every channel is zero or, front to back, the exact opacity in front
// over the ray's own, rounded to accum_bits, reaches the threshold.
#include <algorithm>

#include "erp_tb.h"
#include "sample_gate.h"

using namespace erp::hw;

int main() {
  erp::tb::Bench bench("sample_gate");
  const Formats& f = kDefaultFormats;
  const std::int64_t one = std::int64_t{1} << f.accum_bits, max = one - 1;
  for (int trial = 0; trial < 20; ++trial) {
    const bool f2b = trial % 2 == 1;
    const auto threshold = static_cast<std::uint32_t>(bench.uniform(0, max));
    hls::stream<GateBeat> in("beats");
    hls::stream<GatedColour> out("colours");
    std::vector<GateBeat> sent;
    const int count = 20000;
    for (int i = 0; i < count; ++i) {
      GateBeat b;
      const int kind = static_cast<int>(bench.uniform(0, 3));
      std::uint32_t* channel[4] = {&b.colour.r, &b.colour.g, &b.colour.b, &b.colour.a};
      for (int c = 0; c < 4; ++c) {
        *channel[c] = static_cast<std::uint32_t>(kind == 0   ? 0
                                                 : kind == 1 ? (c == i % 4 ? 1 : 0)
                                                             : bench.uniform(0, max));
      }
      auto near_threshold = [&] {
        return static_cast<std::uint32_t>(
            std::clamp<std::int64_t>(threshold + bench.uniform(-3, 3), 0, max));
      };
      b.in_front =
          i % 3 == 0 ? near_threshold() : static_cast<std::uint32_t>(bench.uniform(0, max));
      b.own = i % 3 == 1 ? near_threshold() : static_cast<std::uint32_t>(bench.uniform(0, max));
      in.write(b);
      sent.push_back(b);
    }
    for (int i = 0; i < count; ++i) sample_gate(f2b, threshold, in, out);
    bench.check(out.size() == sent.size(), "one verdict per beat");
    for (const GateBeat& b : sent) {
      if (out.empty()) break;
      const GatedColour got = out.read();
      // front + (1 - front) * own, the product rounded half up, saturated.
      const std::int64_t through = std::min<std::int64_t>(
          max, b.in_front + (((one - b.in_front) * b.own + one / 2) >> f.accum_bits));
      const bool zero = b.colour.r == 0 && b.colour.g == 0 && b.colour.b == 0 && b.colour.a == 0;
      const bool want = !zero && !(f2b && through >= threshold);
      bench.check(got.keep == want && got.colour.r == b.colour.r && got.colour.g == b.colour.g &&
                      got.colour.b == b.colour.b && got.colour.a == b.colour.a,
                  std::string(f2b ? "f2b" : "b2f") + " front " + std::to_string(b.in_front) +
                      " own " + std::to_string(b.own) + " threshold " + std::to_string(threshold) +
                      ": got keep " + std::to_string(got.keep));
    }
  }
  return bench.finish();
}
