// Compositor C simulation: random, transparent, opaque and saturating beats, back to front
// (the streamed kernel) and front to back, against "over" written out in long double.
#include <cmath>
#include <vector>

#include "compositor.h"
#include "erp_tb.h"

using namespace erp::hw;

namespace {

long double one(const Formats& f) { return std::ldexp(1.0L, f.accum_bits); }
std::uint32_t rounded_clamped(long double x, const Formats& f) {
  const long double r = std::floor(x + 0.5L);
  return static_cast<std::uint32_t>(r > one(f) - 1 ? one(f) - 1 : r);
}

}  // namespace

int main() {
  erp::tb::Bench bench("compositor");
  const Formats& f = kDefaultFormats;
  const std::int64_t max = (std::int64_t{1} << f.accum_bits) - 1;
  auto value = [&](int kind) -> std::uint32_t {
    return static_cast<std::uint32_t>(kind == 0 ? 0 : (kind == 1 ? max : bench.uniform(0, max)));
  };
  auto random_rgba = [&]() {
    const int kind = static_cast<int>(bench.uniform(0, 3));
    return Rgba16{value(kind ? 2 : 0), value(kind ? 2 : 0), value(kind ? 2 : 0), value(kind)};
  };
  hls::stream<CompositorBeat> beats("beats");
  hls::stream<Rgba16> rays("rays");
  std::vector<CompositorBeat> sent;
  const int count = 200000;
  for (int i = 0; i < count; ++i) {
    // Premultiplied colour may exceed alpha here: the kernel must saturate, not wrap.
    CompositorBeat b{random_rgba(), random_rgba()};
    beats.write(b);
    sent.push_back(b);
  }
  compositor(beats, rays, count);
  for (const CompositorBeat& b : sent) {
    const long double through = one(f) - b.sample.a;
    auto over = [&](std::uint32_t s, std::uint32_t p) {
      return rounded_clamped(s + std::floor(through * p / one(f) + 0.5L), f);
    };
    const Rgba16 want{over(b.sample.r, b.partial.r), over(b.sample.g, b.partial.g),
                      over(b.sample.b, b.partial.b), over(b.sample.a, b.partial.a)};
    const Rgba16 got = rays.read();
    bench.check(
        got.r == want.r && got.g == want.g && got.b == want.b && got.a == want.a,
        "b2f sample a=" + std::to_string(b.sample.a) + " partial r=" + std::to_string(b.partial.r));
  }
  for (int i = 0; i < count; ++i) {
    const Rgba16 acc = random_rgba(), s = random_rgba();
    const std::uint32_t front = value(static_cast<int>(bench.uniform(0, 2)));
    auto add = [&](std::uint32_t a, std::uint32_t v, long double through) {
      return rounded_clamped(a + std::floor(through * v / one(f) + 0.5L), f);
    };
    const long double through = one(f) - acc.a;
    const Rgba16 want{add(acc.r, s.r, through), add(acc.g, s.g, through), add(acc.b, s.b, through),
                      add(acc.a, s.a, through)};
    const Rgba16 got = composite_f2b(acc, s, f);
    const std::uint32_t want_opacity = add(front, acc.a, one(f) - front);
    bench.check(got.r == want.r && got.g == want.g && got.b == want.b && got.a == want.a &&
                    opacity_through(front, acc.a, f) == want_opacity,
                "f2b acc a=" + std::to_string(acc.a) + " front " + std::to_string(front));
  }
  return bench.finish();
}
