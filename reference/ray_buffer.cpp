#include "reference/ray_buffer.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "reference/image.h"

namespace erp {
namespace {

// 1/4 l + 1/2 c + 1/4 r per channel: one tap of the Bartlett filter along either axis.
Rgba bartlett(const Rgba& l, const Rgba& c, const Rgba& r) {
  return {0.25f * l.r + 0.5f * c.r + 0.25f * r.r, 0.25f * l.g + 0.5f * c.g + 0.25f * r.g,
          0.25f * l.b + 0.5f * c.b + 0.25f * r.b, 0.25f * l.a + 0.5f * c.a + 0.25f * r.a};
}

Rgba half_sum(const Rgba& a, const Rgba& b) {
  return {0.5f * a.r + 0.5f * b.r, 0.5f * a.g + 0.5f * b.g, 0.5f * a.b + 0.5f * b.b,
          0.5f * a.a + 0.5f * b.a};
}

int floor_half(int v) { return v >= 0 ? v / 2 : -((-v + 1) / 2); }

void run_rows(ThreadPool* pool, int rows, const std::function<void(int)>& row,
              const ThreadPool::Balance* along = nullptr) {
  if (pool == nullptr) {
    for (int r = 0; r < rows; ++r) row(r);
    return;
  }
  auto part = [&](long long b, long long e, int) {
    for (long long r = b; r < e; ++r) row(static_cast<int>(r));
  };
  if (along != nullptr) {
    pool->parallel_for_along(rows, *along, part);
  } else {
    pool->parallel_for(rows, part);
  }
}

}  // namespace

RayBuffer::RayBuffer(const Lattice& lx, const Lattice& ly, ThreadPool* pool) : x(lx), y(ly) {
  rays.resize(static_cast<std::size_t>(lx.count()) * ly.count());
  const std::size_t row = static_cast<std::size_t>(nx());
  run_rows(pool, ny(), [&](int iy) { std::fill_n(&rays[iy * row], row, Rgba{}); });
}

// Both passes go row by row (x fastest, as the buffers are laid out): the x pass filters each
// row of the back window onto the front's columns, the y pass combines whole filtered rows.
// Rays and rows outside the source window read as empty.
RayBuffer bartlett_merge(const RayBuffer& back, const Region& back_region, const Region& front,
                         ThreadPool* pool) {
  RayBuffer out, scratch;
  bartlett_merge_into(back, back_region, front, out, scratch, pool);
  return out;
}

void bartlett_merge_into(const RayBuffer& back, const Region& back_region, const Region& front,
                         RayBuffer& out, RayBuffer& tmp, ThreadPool* pool,
                         const ThreadPool::Balance* along) {
  const int sx = back_region.continuation_shift_x, sy = back_region.continuation_shift_y;
  const Rgba empty{};
  tmp.reshape(front.x, back.y);
  const int bx = back.nx();
  auto filter_x = [&](int iy) {
    const Rgba* in = &back.rays[static_cast<std::size_t>(iy) * bx];
    auto ray = [&](int ix) -> const Rgba& { return ix >= 0 && ix < bx ? in[ix] : empty; };
    Rgba* row = &tmp.at_local(0, iy);
    for (int jx = 0; jx < tmp.nx(); ++jx) {
      const int ix = 2 * (front.x.lo + jx) - sx - back.x.lo;
      row[jx] = bartlett(ray(ix - 1), ray(ix), ray(ix + 1));
    }
  };
  run_rows(pool, back.ny(), filter_x, along);
  out.reshape(front.x, front.y);
  const std::vector<Rgba> empty_row(static_cast<std::size_t>(out.nx()));
  auto tmp_row = [&](int iy) {
    return iy >= 0 && iy < tmp.ny() ? &tmp.at_local(0, iy) : empty_row.data();
  };
  auto filter_y = [&](int jy) {
    const int iy = 2 * (front.y.lo + jy) - sy - tmp.y.lo;
    const Rgba *l = tmp_row(iy - 1), *c = tmp_row(iy), *r = tmp_row(iy + 1);
    Rgba* o = &out.at_local(0, jy);
    for (int jx = 0; jx < out.nx(); ++jx) o[jx] = bartlett(l[jx], c[jx], r[jx]);
  };
  run_rows(pool, out.ny(), filter_y, along);
}

// Row by row as the merge: child k continues parent (k + shift) / 2 when k + shift is even and
// averages the two parents around it otherwise, along x within each parent row, then along y
// between whole rows.
RayBuffer bilinear_split(const RayBuffer& front, const Region& back_region, ThreadPool* pool) {
  const int sx = back_region.continuation_shift_x, sy = back_region.continuation_shift_y;
  const Rgba empty{};
  RayBuffer tmp, out;
  tmp.reshape(back_region.x, front.y);
  const int fx = front.nx();
  run_rows(pool, front.ny(), [&](int iy) {
    const Rgba* in = &front.rays[static_cast<std::size_t>(iy) * fx];
    auto ray = [&](int jx) -> const Rgba& {
      const int ix = jx - front.x.lo;
      return ix >= 0 && ix < fx ? in[ix] : empty;
    };
    Rgba* out = &tmp.at_local(0, iy);
    for (int kx = 0; kx < tmp.nx(); ++kx) {
      const int twice = back_region.x.lo + kx + sx;
      const int half = floor_half(twice);
      out[kx] = (twice & 1) == 0 ? ray(half) : half_sum(ray(half), ray(half + 1));
    }
  });
  out.reshape(back_region.x, back_region.y);
  const std::vector<Rgba> empty_row(static_cast<std::size_t>(out.nx()));
  auto tmp_row = [&](int jy) {
    const int iy = jy - tmp.y.lo;
    return iy >= 0 && iy < tmp.ny() ? &tmp.at_local(0, iy) : empty_row.data();
  };
  run_rows(pool, out.ny(), [&](int ky) {
    const int twice = back_region.y.lo + ky + sy;
    const int half = floor_half(twice);
    Rgba* o = &out.at_local(0, ky);
    if ((twice & 1) == 0) {
      std::copy_n(tmp_row(half), out.nx(), o);
      return;
    }
    const Rgba *a = tmp_row(half), *b = tmp_row(half + 1);
    for (int kx = 0; kx < out.nx(); ++kx) o[kx] = half_sum(a[kx], b[kx]);
  });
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
