// Highway compiles this file once per target (foreach_target.h) and dispatches at run time.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "reference/sample_kernels.cpp"
#include "reference/sample_kernels.h"

#include <algorithm>
#include <cmath>

// foreach_target.h must come first, and the math header after highway.h.
// clang-format off
#include <hwy/foreach_target.h>
#include <hwy/highway.h>
#include <hwy/contrib/math/math-inl.h>
// clang-format on

HWY_BEFORE_NAMESPACE();
namespace erp {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void InterpolateRow(const float* in, const int* index, const float* frac, float* out,
                    std::size_t n) {
  const hn::ScalableTag<float> d;
  const hn::RebindToSigned<decltype(d)> di;
  const std::size_t lanes = hn::Lanes(d);
  std::size_t c = 0;
  for (; c + lanes <= n; c += lanes) {
    const auto i = hn::LoadU(di, index + c);
    const auto v0 = hn::GatherIndex(d, in, i);
    const auto v1 = hn::GatherIndex(d, in + 1, i);
    hn::StoreU(hn::Add(v0, hn::Mul(hn::LoadU(d, frac + c), hn::Sub(v1, v0))), d, out + c);
  }
  for (; c < n; ++c) {
    const float* v = in + index[c];
    out[c] = v[0] + frac[c] * (v[1] - v[0]);
  }
}

std::size_t SampleRow(const float* top, const float* bottom, float fy, float scale, const float* lo,
                      const float* hi, int ranges, float* value, int* visible, std::size_t n) {
  const hn::ScalableTag<float> d;
  const hn::RebindToSigned<decltype(d)> di;
  const std::size_t lanes = hn::Lanes(d);
  const auto vfy = hn::Set(d, fy);
  const auto vscale = hn::Set(d, scale);
  std::size_t c = 0, count = 0;
  for (; c + lanes <= n; c += lanes) {
    const auto t0 = hn::LoadU(d, top + c);
    const auto v = hn::Add(t0, hn::Mul(vfy, hn::Sub(hn::LoadU(d, bottom + c), t0)));
    hn::StoreU(v, d, value + c);
    const auto f = hn::Mul(v, vscale);
    auto live = hn::FirstN(d, 0);
    for (int k = 0; k < ranges; ++k) {
      live = hn::Or(live, hn::And(hn::Ge(f, hn::Set(d, lo[k])), hn::Lt(f, hn::Set(d, hi[k]))));
    }
    const auto columns = hn::Add(hn::Iota(di, 0), hn::Set(di, static_cast<int>(c)));
    count += hn::CompressStore(columns, hn::RebindMask(di, live), di, visible + count);
  }
  for (; c < n; ++c) {
    const float v = top[c] + fy * (bottom[c] - top[c]);
    value[c] = v;
    const float f = v * scale;
    bool live = false;
    for (int k = 0; k < ranges; ++k) live = live || (f >= lo[k] && f < hi[k]);
    if (live) visible[count++] = static_cast<int>(c);
  }
  return count;
}

void LookupColours(const float* table, int entries, const float* value, const int* columns,
                   std::size_t n, float* r, float* g, float* b, float* a) {
  const hn::ScalableTag<float> d;
  const hn::RebindToSigned<decltype(d)> di;
  const std::size_t lanes = hn::Lanes(d);
  const auto scale = hn::Set(d, static_cast<float>(entries - 1));
  const auto zero = hn::Zero(di), last = hn::Set(di, entries - 2);
  float* out[4] = {r, g, b, a};
  std::size_t k = 0;
  for (; k + lanes <= n; k += lanes) {
    const auto f = hn::Mul(hn::GatherIndex(d, value, hn::LoadU(di, columns + k)), scale);
    const auto i = hn::Min(hn::Max(hn::ConvertTo(di, f), zero), last);
    const auto t = hn::Sub(f, hn::ConvertTo(d, i));
    const auto at = hn::ShiftLeft<2>(i);
    for (int ch = 0; ch < 4; ++ch) {
      const auto p = hn::GatherIndex(d, table + ch, at);
      const auto q = hn::GatherIndex(d, table + 4 + ch, at);
      hn::StoreU(hn::Add(p, hn::Mul(t, hn::Sub(q, p))), d, out[ch] + k);
    }
  }
  for (; k < n; ++k) {
    const float f = value[columns[k]] * static_cast<float>(entries - 1);
    int i = static_cast<int>(f);
    i = i < 0 ? 0 : (i > entries - 2 ? entries - 2 : i);
    const float t = f - static_cast<float>(i);
    for (int ch = 0; ch < 4; ++ch) {
      const float p = table[4 * i + ch], q = table[4 * i + 4 + ch];
      out[ch][k] = p + t * (q - p);
    }
  }
}

void GradientSamples(const GradientSlices& s, int y, float fy, const int* x_index,
                     const float* x_frac, const int* columns, std::size_t n, float* gx, float* gy,
                     float* gz) {
  const hn::ScalableTag<float> d;
  const hn::RebindToSigned<decltype(d)> di;
  const std::size_t lanes = hn::Lanes(d);
  const int nx = s.nx;
  // The two voxel rows of the footprint, their y neighbours (clamped) and y scales.
  const int rows[2] = {y, y + 1};
  int below[2], above[2];
  float scale_y[2];
  for (int j = 0; j < 2; ++j) {
    below[j] = std::max(rows[j] - 1, 0), above[j] = std::min(rows[j] + 1, s.ny - 1);
    scale_y[j] = s.scale_y[above[j] - below[j]];
  }
  auto row = [&](const float* plane, int r) { return plane + static_cast<std::size_t>(r) * nx; };
  const auto vfy = hn::Set(d, fy);
  const auto zero = hn::Zero(di), one = hn::Set(di, 1), edge = hn::Set(di, nx - 1);
  const auto two = hn::Set(di, 2);
  const auto scale_x1 = hn::Set(d, s.scale_x[1]), scale_x2 = hn::Set(d, s.scale_x[2]);
  const auto scale_z = hn::Set(d, s.scale_z);
  std::size_t k = 0;
  for (; k + lanes <= n; k += lanes) {
    const auto c = hn::LoadU(di, columns + k);
    const auto x = hn::GatherIndex(di, x_index, c);
    const auto fx = hn::GatherIndex(d, x_frac, c);
    hn::Vec<decltype(d)> corner[2][2][3];  // [row][column][component]
    for (int i = 0; i < 2; ++i) {
      const auto xi = hn::Add(x, hn::Set(di, i));
      const auto x0 = hn::Max(hn::Sub(xi, one), zero), x1 = hn::Min(hn::Add(xi, one), edge);
      const auto sx =
          hn::IfThenElse(hn::RebindMask(d, hn::Eq(hn::Sub(x1, x0), two)), scale_x2, scale_x1);
      for (int j = 0; j < 2; ++j) {
        const float* here = row(s.here, rows[j]);
        corner[j][i][0] =
            hn::Mul(hn::Sub(hn::GatherIndex(d, here, x1), hn::GatherIndex(d, here, x0)), sx);
        corner[j][i][1] = hn::Mul(hn::Sub(hn::GatherIndex(d, row(s.here, above[j]), xi),
                                          hn::GatherIndex(d, row(s.here, below[j]), xi)),
                                  hn::Set(d, scale_y[j]));
        corner[j][i][2] = hn::Mul(hn::Sub(hn::GatherIndex(d, row(s.after, rows[j]), xi),
                                          hn::GatherIndex(d, row(s.before, rows[j]), xi)),
                                  scale_z);
      }
    }
    float* out[3] = {gx, gy, gz};
    for (int comp = 0; comp < 3; ++comp) {
      const auto top =
          hn::Add(corner[0][0][comp], hn::Mul(fx, hn::Sub(corner[0][1][comp], corner[0][0][comp])));
      const auto bottom =
          hn::Add(corner[1][0][comp], hn::Mul(fx, hn::Sub(corner[1][1][comp], corner[1][0][comp])));
      hn::StoreU(hn::Add(top, hn::Mul(vfy, hn::Sub(bottom, top))), d, out[comp] + k);
    }
  }
  for (; k < n; ++k) {
    const int x = x_index[columns[k]];
    const float fx = x_frac[columns[k]];
    float corner[2][2][3];
    for (int i = 0; i < 2; ++i) {
      const int xi = x + i, x0 = std::max(xi - 1, 0), x1 = std::min(xi + 1, nx - 1);
      for (int j = 0; j < 2; ++j) {
        const float* here = row(s.here, rows[j]);
        corner[j][i][0] = (here[x1] - here[x0]) * s.scale_x[x1 - x0];
        corner[j][i][1] = (row(s.here, above[j])[xi] - row(s.here, below[j])[xi]) * scale_y[j];
        corner[j][i][2] = (row(s.after, rows[j])[xi] - row(s.before, rows[j])[xi]) * s.scale_z;
      }
    }
    float* out[3] = {gx, gy, gz};
    for (int comp = 0; comp < 3; ++comp) {
      const float top = corner[0][0][comp] + fx * (corner[0][1][comp] - corner[0][0][comp]);
      const float bottom = corner[1][0][comp] + fx * (corner[1][1][comp] - corner[1][0][comp]);
      out[comp][k] = top + fy * (bottom - top);
    }
  }
}

void ShadeSamples(const ShadeParams& p, const float* gx, const float* gy, const float* gz, float* r,
                  float* g, float* b, const float* a, std::size_t n) {
  const hn::ScalableTag<float> d;
  const std::size_t lanes = hn::Lanes(d);
  const auto one = hn::Set(d, 1.0f), zero = hn::Zero(d);
  std::size_t c = 0;
  if (!p.phong) {
    for (; c + lanes <= n; c += lanes) {
      const auto alpha = hn::LoadU(d, a + c);
      for (float* channel : {r, g, b}) {
        hn::StoreU(hn::Mul(hn::Min(one, hn::LoadU(d, channel + c)), alpha), d, channel + c);
      }
    }
    for (; c < n; ++c) {
      for (float* channel : {r, g, b}) channel[c] = std::min(1.0f, channel[c]) * a[c];
    }
    return;
  }
  const auto lx = hn::Set(d, p.lx), ly = hn::Set(d, p.ly), lz = hn::Set(d, p.lz);
  const auto fade_at = hn::Set(d, p.gradient_fade), ambient = hn::Set(d, p.ambient);
  const auto diffuse = hn::Set(d, p.diffuse), specular = hn::Set(d, p.specular);
  const auto shininess = hn::Set(d, p.shininess);
  const float power_of_zero = p.shininess == 0 ? 1.0f : 0.0f;
  for (; c + lanes <= n; c += lanes) {
    const auto x = hn::LoadU(d, gx + c), y = hn::LoadU(d, gy + c), z = hn::LoadU(d, gz + c);
    const auto length = hn::Sqrt(hn::Add(hn::Add(hn::Mul(x, x), hn::Mul(y, y)), hn::Mul(z, z)));
    const auto fade = hn::Min(one, hn::Div(length, fade_at));
    const auto dot = hn::Abs(hn::Add(hn::Add(hn::Mul(x, lx), hn::Mul(y, ly)), hn::Mul(z, lz)));
    const auto lit = hn::Gt(length, zero);
    const auto ndotl = hn::IfThenElseZero(lit, hn::Div(dot, hn::IfThenElse(lit, length, one)));
    const auto facing = hn::Add(ndotl, hn::Mul(hn::Sub(one, ndotl), hn::Sub(one, fade)));
    const auto shade = hn::Add(ambient, hn::Mul(diffuse, facing));
    const auto positive = hn::Gt(ndotl, zero);
    const auto power = hn::IfThenElse(
        positive, hn::Exp(d, hn::Mul(shininess, hn::Log(d, hn::IfThenElse(positive, ndotl, one)))),
        hn::Set(d, power_of_zero));
    const auto highlight = hn::Mul(hn::Mul(specular, power), fade);
    const auto alpha = hn::LoadU(d, a + c);
    for (float* channel : {r, g, b}) {
      const auto lit_colour = hn::Add(hn::Mul(hn::LoadU(d, channel + c), shade), highlight);
      hn::StoreU(hn::Mul(hn::Min(one, lit_colour), alpha), d, channel + c);
    }
  }
  for (; c < n; ++c) {
    const float length = std::sqrt(gx[c] * gx[c] + gy[c] * gy[c] + gz[c] * gz[c]);
    const float fade = std::min(1.0f, length / p.gradient_fade);
    const float ndotl =
        length > 0 ? std::fabs(gx[c] * p.lx + gy[c] * p.ly + gz[c] * p.lz) / length : 0.0f;
    const float shade = p.ambient + p.diffuse * (ndotl + (1 - ndotl) * (1 - fade));
    const float highlight = p.specular * std::pow(ndotl, p.shininess) * fade;
    for (float* channel : {r, g, b}) {
      channel[c] = std::min(1.0f, channel[c] * shade + highlight) * a[c];
    }
  }
}

}  // namespace HWY_NAMESPACE
}  // namespace erp
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace erp {

HWY_EXPORT(InterpolateRow);
HWY_EXPORT(SampleRow);
HWY_EXPORT(ShadeSamples);
HWY_EXPORT(LookupColours);
HWY_EXPORT(GradientSamples);

void interpolate_row(const float* in, const int* index, const float* frac, float* out,
                     std::size_t n) {
  HWY_DYNAMIC_DISPATCH(InterpolateRow)(in, index, frac, out, n);
}

std::size_t sample_row(const float* top, const float* bottom, float fy, float scale,
                       const float* lo, const float* hi, int ranges, float* value, int* visible,
                       std::size_t n) {
  return HWY_DYNAMIC_DISPATCH(SampleRow)(top, bottom, fy, scale, lo, hi, ranges, value, visible, n);
}

void lookup_colours(const float* table, int entries, const float* value, const int* columns,
                    std::size_t n, float* r, float* g, float* b, float* a) {
  HWY_DYNAMIC_DISPATCH(LookupColours)(table, entries, value, columns, n, r, g, b, a);
}

void gradient_samples(const GradientSlices& s, int y, float fy, const int* x_index,
                      const float* x_frac, const int* columns, std::size_t n, float* gx, float* gy,
                      float* gz) {
  HWY_DYNAMIC_DISPATCH(GradientSamples)(s, y, fy, x_index, x_frac, columns, n, gx, gy, gz);
}

void shade_samples(const ShadeParams& p, const float* gx, const float* gy, const float* gz,
                   float* r, float* g, float* b, const float* a, std::size_t n) {
  HWY_DYNAMIC_DISPATCH(ShadeSamples)(p, gx, gy, gz, r, g, b, a, n);
}

}  // namespace erp
#endif
