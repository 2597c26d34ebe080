#include "reference/ray_buffer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "reference/image.h"

namespace erp {
namespace {

Rgba scaled_sum(const Rgba& a, float wa, const Rgba& b, float wb) {
  return {wa * a.r + wb * b.r, wa * a.g + wb * b.g, wa * a.b + wb * b.b, wa * a.a + wb * b.a};
}

// One axis of the merge: out[j] = 1/4 in[c-1] + 1/2 in[c] + 1/4 in[c+1], c = 2j - shift, read
// through `fetch(k)` which returns empty outside the source window.
template <typename Fetch>
Rgba bartlett_tap(Fetch fetch, int centre) {
  const Rgba l = fetch(centre - 1), c = fetch(centre), r = fetch(centre + 1);
  return {0.25f * l.r + 0.5f * c.r + 0.25f * r.r, 0.25f * l.g + 0.5f * c.g + 0.25f * r.g,
          0.25f * l.b + 0.5f * c.b + 0.25f * r.b, 0.25f * l.a + 0.5f * c.a + 0.25f * r.a};
}

// One axis of the split: child k continues parent (k + shift) / 2 when k + shift is even and
// averages the two parents around it otherwise.
template <typename Fetch>
Rgba split_tap(Fetch fetch, int child, int shift) {
  const int twice = child + shift;
  const int floor_half = twice >= 0 ? twice / 2 : -((-twice + 1) / 2);
  if ((twice & 1) == 0) return fetch(floor_half);
  return scaled_sum(fetch(floor_half), 0.5f, fetch(floor_half + 1), 0.5f);
}

}  // namespace

RayBuffer bartlett_merge(const RayBuffer& back, const Region& back_region, const Region& front) {
  const int sx = back_region.continuation_shift_x, sy = back_region.continuation_shift_y;
  // x pass over every row of the back window, then y pass.
  RayBuffer tmp(front.x, back.y);
  for (int iy = 0; iy < back.ny(); ++iy) {
    auto fetch = [&](int kx) {
      const int ix = kx - back.x.lo;
      return ix >= 0 && ix < back.nx() ? back.at_local(ix, iy) : Rgba{};
    };
    for (int jx = 0; jx < tmp.nx(); ++jx) {
      tmp.at_local(jx, iy) = bartlett_tap(fetch, 2 * (front.x.lo + jx) - sx);
    }
  }
  RayBuffer out(front.x, front.y);
  for (int jx = 0; jx < out.nx(); ++jx) {
    auto fetch = [&](int ky) {
      const int iy = ky - tmp.y.lo;
      return iy >= 0 && iy < tmp.ny() ? tmp.at_local(jx, iy) : Rgba{};
    };
    for (int jy = 0; jy < out.ny(); ++jy) {
      out.at_local(jx, jy) = bartlett_tap(fetch, 2 * (front.y.lo + jy) - sy);
    }
  }
  return out;
}

RayBuffer bilinear_split(const RayBuffer& front, const Region& back_region) {
  const int sx = back_region.continuation_shift_x, sy = back_region.continuation_shift_y;
  RayBuffer tmp(back_region.x, front.y);
  for (int iy = 0; iy < front.ny(); ++iy) {
    auto fetch = [&](int jx) {
      const int ix = jx - front.x.lo;
      return ix >= 0 && ix < front.nx() ? front.at_local(ix, iy) : Rgba{};
    };
    for (int kx = 0; kx < tmp.nx(); ++kx) {
      tmp.at_local(kx, iy) = split_tap(fetch, back_region.x.lo + kx, sx);
    }
  }
  RayBuffer out(back_region.x, back_region.y);
  for (int kx = 0; kx < out.nx(); ++kx) {
    auto fetch = [&](int jy) {
      const int iy = jy - tmp.y.lo;
      return iy >= 0 && iy < tmp.ny() ? tmp.at_local(kx, iy) : Rgba{};
    };
    for (int ky = 0; ky < out.ny(); ++ky) {
      out.at_local(kx, ky) = split_tap(fetch, back_region.y.lo + ky, sy);
    }
  }
  return out;
}

BaseplaneDifference compare_baseplanes(const RayBuffer& a, const RayBuffer& b) {
  if (a.x.lo != b.x.lo || a.x.hi != b.x.hi || a.y.lo != b.y.lo || a.y.hi != b.y.hi ||
      a.rays.size() != b.rays.size()) {
    throw std::invalid_argument("compare_baseplanes: the windows differ");
  }
  BaseplaneDifference d;
  double sum_sq = 0;
  for (std::size_t k = 0; k < a.rays.size(); ++k) {
    const Rgba &p = a.rays[k], &q = b.rays[k];
    if (!(p.a > 0 || q.a > 0)) continue;
    ++d.covered_rays;
    for (double diff : {p.r - q.r, p.g - q.g, p.b - q.b, p.a - q.a}) {
      const double levels = std::fabs(diff) * 255.0;
      sum_sq += levels * levels;
      d.max_abs = std::max(d.max_abs, levels);
    }
  }
  d.psnr_db = psnr_db(sum_sq, 4.0 * static_cast<double>(d.covered_rays));
  return d;
}

}  // namespace erp
