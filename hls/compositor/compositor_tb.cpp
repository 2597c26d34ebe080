// Compositor C simulation: random, transparent, opaque and saturating beats, back to front
// (the streamed kernel) and front to back. The reference is "over" from its definition: a
// channel word v stands for v / 2^accum_bits, out = front + (1 - front.a) * back exactly in
// rationals, saturated to the largest word; the kernel promises the nearest word (within 1/2
// LSB, either way at a tie), and its Vitis top must stream exactly composite_b2f().
#include <vector>

#include "compositor.h"
#include "erp_exact.h"
#include "erp_tb.h"

using namespace erp::hw;
using erp::tb::Exact;

namespace {

// front + (1 - front_alpha) * back, in words, saturated to [0, 2^F - 1].
Exact over(std::uint32_t front, std::uint32_t front_alpha, std::uint32_t back, const Formats& f) {
  const erp::tb::i128 one = static_cast<erp::tb::i128>(1) << f.accum_bits;
  const Exact exact = Exact::of(front) + Exact::ratio((one - front_alpha) * back, one);
  return erp::tb::clamp(exact, Exact::of(0), Exact::of(one - 1));
}

bool nearest(std::uint32_t got, Exact exact) {
  return erp::tb::within(got, exact, Exact::ratio(1, 2));
}

bool nearest_over(const Rgba16& got, const Rgba16& front, const Rgba16& back, const Formats& f) {
  return nearest(got.r, over(front.r, front.a, back.r, f)) &&
         nearest(got.g, over(front.g, front.a, back.g, f)) &&
         nearest(got.b, over(front.b, front.a, back.b, f)) &&
         nearest(got.a, over(front.a, front.a, back.a, f));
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
  for (int i = 0; i < count; ++i) compositor(beats, rays);
  for (const CompositorBeat& b : sent) {
    const Rgba16 got = rays.read();
    const Rgba16 want = composite_b2f(b.partial, b.sample, f);
    const std::string what =
        "sample a=" + std::to_string(b.sample.a) + " partial r=" + std::to_string(b.partial.r);
    bench.check(got.r == want.r && got.g == want.g && got.b == want.b && got.a == want.a,
                "b2f top differs from composite_b2f(): " + what);
    bench.check(nearest_over(got, b.sample, b.partial, f), "b2f not the nearest word: " + what);
  }
  for (int i = 0; i < count; ++i) {
    const Rgba16 acc = random_rgba(), s = random_rgba();
    const std::uint32_t front = value(static_cast<int>(bench.uniform(0, 2)));
    const Rgba16 got = composite_f2b(acc, s, f);
    bench.check(nearest_over(got, acc, s, f), "f2b acc a=" + std::to_string(acc.a));
    bench.check(nearest(opacity_through(front, acc.a, f), over(front, front, acc.a, f)),
                "opacity through front " + std::to_string(front));
  }
  return bench.finish();
}
