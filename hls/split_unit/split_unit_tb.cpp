// Split unit C simulation: random source and destination windows, shifts and offsets (edges,
// rays outside the source, windows apart), rays empty, full or random, streamed through the
// top; every split ray must equal bilinear_split()'s, and every source ray be consumed.
#include <vector>

#include "erp_tb.h"
#include "split_unit.h"

using namespace erp::hw;

int main() {
  erp::tb::Bench bench("split_unit");
  const Formats& f = kDefaultFormats;
  const std::int64_t max = (std::int64_t{1} << f.accum_bits) - 1;
  for (int trial = 0; trial < 400; ++trial) {
    auto axis = [&] {
      return WindowAxis{static_cast<int>(bench.uniform(-40, 40)),
                        static_cast<int>(bench.uniform(1, 40))};
    };
    const WindowAxis sx = axis(), sy = axis(), dx = axis(), dy = axis();
    const int shift_x = static_cast<int>(bench.uniform(-30, 30)),
              shift_y = static_cast<int>(bench.uniform(-30, 30));
    std::vector<Rgba16> src(static_cast<std::size_t>(sx.count) * sy.count);
    for (Rgba16& r : src) {
      const int kind = static_cast<int>(bench.uniform(0, 3));
      auto v = [&] {
        return static_cast<std::uint32_t>(kind == 0 ? 0
                                                    : (kind == 1 ? max : bench.uniform(0, max)));
      };
      r = {v(), v(), v(), v()};
    }
    std::vector<Rgba16> want(static_cast<std::size_t>(dx.count) * dy.count);
    bilinear_split(src.data(), sx, sy, shift_x, shift_y, want.data(), dx, dy, f);
    hls::stream<Rgba16> source("source"), split("split");
    for (const Rgba16& r : src) source.write(r);
    split_unit(sx.first, sx.count, sy.first, sy.count, dx.first, dx.count, dy.first, dy.count,
               shift_x, shift_y, source, split);
    const std::string what = "trial " + std::to_string(trial);
    bench.check(source.empty(), what + ": source rays left unread");
    bench.check(split.size() == want.size(), what + ": " + std::to_string(split.size()) +
                                                 " rays for " + std::to_string(want.size()));
    for (std::size_t k = 0; k < want.size() && !split.empty(); ++k) {
      const Rgba16 got = split.read(), &w = want[k];
      bench.check(got.r == w.r && got.g == w.g && got.b == w.b && got.a == w.a,
                  what + " ray " + std::to_string(k) + ": got a " + std::to_string(got.a) +
                      " expected " + std::to_string(w.a));
    }
  }
  return bench.finish();
}
