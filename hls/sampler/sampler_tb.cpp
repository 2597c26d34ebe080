// Sampler C simulation: random slices and positions (edges, the last voxel, exact voxel
// centres) against bilinear interpolation computed exactly in rationals and rounded half up.
#include <cmath>
#include <vector>

#include "erp_tb.h"
#include "sampler.h"

using namespace erp::hw;

int main() {
  erp::tb::Bench bench("sampler");
  const Formats& f = kDefaultFormats;
  const int one = 1 << f.weight_bits;
  static std::uint16_t slice[kMaxSliceSide * kMaxSliceSide];
  for (int trial = 0; trial < 200; ++trial) {
    const int nx = static_cast<int>(bench.uniform(2, kMaxSliceSide)),
              ny = static_cast<int>(bench.uniform(2, kMaxSliceSide));
    const int max = (1 << f.voxel_bits) - 1;
    for (int i = 0; i < nx * ny; ++i) {
      const int kind = static_cast<int>(bench.uniform(0, 9));
      slice[i] =
          static_cast<std::uint16_t>(kind == 0 ? 0 : (kind == 1 ? max : bench.uniform(0, max)));
    }
    hls::stream<SamplerRequest> requests("requests");
    hls::stream<std::uint16_t> samples("samples");
    std::vector<SamplerRequest> sent;
    const int count = 1000;
    for (int i = 0; i < count; ++i) {
      SamplerRequest r;
      auto coordinate = [&](int n) {
        switch (bench.uniform(0, 5)) {
          case 0:
            return 0;
          case 1:
            return (n - 1) * one;  // the last voxel, full weight from its neighbour
          case 2:
            return static_cast<int>(bench.uniform(0, n - 1)) * one;  // a voxel centre
          default:
            return static_cast<int>(bench.uniform(0, (n - 1) * one));
        }
      };
      r.x_weighted = coordinate(nx);
      r.y_weighted = coordinate(ny);
      requests.write(r);
      sent.push_back(r);
    }
    hls::stream<std::uint16_t> voxels("voxels");
    for (int i = 0; i < nx * ny; ++i) voxels.write(slice[i]);
    sampler(voxels, nx, ny, requests, samples, count);
    for (const SamplerRequest& r : sent) {
      const double x = static_cast<double>(r.x_weighted) / one,
                   y = static_cast<double>(r.y_weighted) / one;
      const int ix = std::min(static_cast<int>(std::floor(x)), nx - 2);
      const int iy = std::min(static_cast<int>(std::floor(y)), ny - 2);
      const double fx = x - ix, fy = y - iy;
      auto v = [&](int dx, int dy) { return static_cast<double>(slice[(iy + dy) * nx + ix + dx]); };
      const double exact =
          (v(0, 0) * (1 - fx) + v(1, 0) * fx) * (1 - fy) + (v(0, 1) * (1 - fx) + v(1, 1) * fx) * fy;
      const long expected = static_cast<long>(std::floor(exact + 0.5));
      const std::uint16_t got = samples.read();
      bench.check(got == expected, "position (" + std::to_string(x) + ", " + std::to_string(y) +
                                       "): got " + std::to_string(got) + " expected " +
                                       std::to_string(expected));
    }
  }
  return bench.finish();
}
