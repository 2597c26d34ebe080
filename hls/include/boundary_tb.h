#pragma once
// Shared by the C simulations of the resampler's streaming units (merge_unit, split_unit):
// random source and destination windows, shifts and offsets (edges, rays outside the source,
// windows apart), rays empty, full or random, streamed through the unit's top; every output ray
// must equal the golden filter's over the whole window, and every source ray be consumed.

#include <string>
#include <vector>

#include "../resampler/resampler.h"
#include "erp_tb.h"

namespace erp::tb {

// `top(src_x_first, src_x_count, ..., shift_y, source, out)` is the unit; `golden(src, sx, sy,
// shift_x, shift_y, dst, dx, dy)` the whole-window filter it must equal.
template <typename Top, typename Golden>
int check_boundary_top(const char* name, Top top, Golden golden) {
  using namespace erp::hw;
  Bench bench(name);
  const std::int64_t max = (std::int64_t{1} << kDefaultFormats.accum_bits) - 1;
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
    golden(src.data(), sx, sy, shift_x, shift_y, want.data(), dx, dy);
    hls::stream<Rgba16> source("source"), out("out");
    for (const Rgba16& r : src) source.write(r);
    top(sx.first, sx.count, sy.first, sy.count, dx.first, dx.count, dy.first, dy.count, shift_x,
        shift_y, source, out);
    const std::string what = "trial " + std::to_string(trial);
    bench.check(source.empty(), what + ": source rays left unread");
    bench.check(out.size() == want.size(), what + ": " + std::to_string(out.size()) + " rays for " +
                                               std::to_string(want.size()));
    for (std::size_t k = 0; k < want.size() && !out.empty(); ++k) {
      const Rgba16 got = out.read(), &w = want[k];
      bench.check(got.r == w.r && got.g == w.g && got.b == w.b && got.a == w.a,
                  what + " ray " + std::to_string(k) + ": got a " + std::to_string(got.a) +
                      " expected " + std::to_string(w.a));
    }
  }
  return bench.finish();
}

}  // namespace erp::tb
