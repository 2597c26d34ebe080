// Resampler C simulation: random windows, shifts and offsets between source and destination
// windows (so edges and missing rays are exercised), against the merge and split computed
// separably in exact integer sums and rounded once.
#include <cmath>
#include <vector>

#include "erp_tb.h"
#include "resampler.h"

using namespace erp::hw;

namespace {

std::int64_t at(const std::vector<std::int64_t>& v, WindowAxis x, WindowAxis y, int kx, int ky) {
  if (kx < x.first || kx >= x.first + x.count || ky < y.first || ky >= y.first + y.count) return 0;
  return v[static_cast<std::size_t>(ky - y.first) * x.count + (kx - x.first)];
}

int floor_div2(int v) { return static_cast<int>(std::floor(v / 2.0)); }

}  // namespace

int main() {
  erp::tb::Bench bench("resampler");
  const Formats& f = kDefaultFormats;
  const std::int64_t max = (std::int64_t{1} << f.accum_bits) - 1;
  for (int trial = 0; trial < 300; ++trial) {
    const WindowAxis sx{static_cast<int>(bench.uniform(-40, 40)),
                        static_cast<int>(bench.uniform(1, 40))};
    const WindowAxis sy{static_cast<int>(bench.uniform(-40, 40)),
                        static_cast<int>(bench.uniform(1, 40))};
    const WindowAxis dx{static_cast<int>(bench.uniform(-40, 40)),
                        static_cast<int>(bench.uniform(1, 40))};
    const WindowAxis dy{static_cast<int>(bench.uniform(-40, 40)),
                        static_cast<int>(bench.uniform(1, 40))};
    const int shift_x = static_cast<int>(bench.uniform(-30, 30)),
              shift_y = static_cast<int>(bench.uniform(-30, 30));
    std::vector<Rgba16> src(static_cast<std::size_t>(sx.count) * sy.count);
    std::vector<std::int64_t> channel[4];
    for (auto& c : channel) c.resize(src.size());
    for (std::size_t i = 0; i < src.size(); ++i) {
      const int kind = static_cast<int>(bench.uniform(0, 3));
      std::uint32_t v[4];
      for (int c = 0; c < 4; ++c) {
        v[c] =
            static_cast<std::uint32_t>(kind == 0 ? 0 : (kind == 1 ? max : bench.uniform(0, max)));
        channel[c][i] = v[c];
      }
      src[i] = {v[0], v[1], v[2], v[3]};
    }
    std::vector<Rgba16> merged(static_cast<std::size_t>(dx.count) * dy.count);
    std::vector<Rgba16> split(merged.size());
    bartlett_merge(src.data(), sx, sy, shift_x, shift_y, merged.data(), dx, dy, f);
    bilinear_split(src.data(), sx, sy, shift_x, shift_y, split.data(), dx, dy, f);
    // The Vitis top streams the same merge, one window in and one ray out per beat.
    std::vector<MergeWindow> windows;
    merge_windows(src.data(), sx, sy, shift_x, shift_y, dx, dy, windows);
    hls::stream<MergeWindow> window_stream("windows");
    hls::stream<Rgba16> ray_stream("rays");
    for (const MergeWindow& w : windows) window_stream.write(w);
    for (std::size_t k = 0; k < windows.size(); ++k) resampler(window_stream, ray_stream);
    bench.check(ray_stream.size() == merged.size() && window_stream.empty(),
                "top trial " + std::to_string(trial) + ": " + std::to_string(ray_stream.size()) +
                    " rays for " + std::to_string(merged.size()) + " windows");
    for (std::size_t k = 0; k < merged.size() && !ray_stream.empty(); ++k) {
      const Rgba16 r = ray_stream.read(), &m = merged[k];
      bench.check(r.r == m.r && r.g == m.g && r.b == m.b && r.a == m.a,
                  "top trial " + std::to_string(trial) + " ray " + std::to_string(k) + ": got " +
                      std::to_string(r.a) + " expected " + std::to_string(m.a));
    }
    for (int jy = 0; jy < dy.count; ++jy) {
      for (int jx = 0; jx < dx.count; ++jx) {
        const int cx = 2 * (dx.first + jx) - shift_x, cy = 2 * (dy.first + jy) - shift_y;
        // Split parents: (k + shift) / 2, or the two around it.
        const int tx = dx.first + jx + shift_x, ty = dy.first + jy + shift_y;
        std::uint32_t want_merge[4], want_split[4];
        for (int c = 0; c < 4; ++c) {
          std::int64_t rows[3];
          for (int d = -1; d <= 1; ++d) {
            rows[d + 1] = at(channel[c], sx, sy, cx - 1, cy + d) +
                          2 * at(channel[c], sx, sy, cx, cy + d) +
                          at(channel[c], sx, sy, cx + 1, cy + d);
          }
          want_merge[c] = static_cast<std::uint32_t>((rows[0] + 2 * rows[1] + rows[2] + 8) / 16);
          const int px0 = floor_div2(tx), px1 = (tx % 2 == 0) ? px0 : px0 + 1;
          const int py0 = floor_div2(ty), py1 = (ty % 2 == 0) ? py0 : py0 + 1;
          const std::int64_t sum =
              at(channel[c], sx, sy, px0, py0) + at(channel[c], sx, sy, px1, py0) +
              at(channel[c], sx, sy, px0, py1) + at(channel[c], sx, sy, px1, py1);
          want_split[c] = static_cast<std::uint32_t>((sum + 2) / 4);
        }
        const Rgba16& m = merged[static_cast<std::size_t>(jy) * dx.count + jx];
        const Rgba16& s = split[static_cast<std::size_t>(jy) * dx.count + jx];
        bench.check(m.r == want_merge[0] && m.g == want_merge[1] && m.b == want_merge[2] &&
                        m.a == want_merge[3],
                    "merge trial " + std::to_string(trial) + " ray (" + std::to_string(jx) + "," +
                        std::to_string(jy) + "): got " + std::to_string(m.a) + " expected " +
                        std::to_string(want_merge[3]));
        bench.check(s.r == want_split[0] && s.g == want_split[1] && s.b == want_split[2] &&
                        s.a == want_split[3],
                    "split trial " + std::to_string(trial) + " ray (" + std::to_string(jx) + "," +
                        std::to_string(jy) + "): got " + std::to_string(s.a) + " expected " +
                        std::to_string(want_split[3]));
      }
    }
  }
  return bench.finish();
}
