// Highway compiles this file once per target (foreach_target.h) and dispatches at run time.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "reference/sample_kernels.cpp"
#include "reference/sample_kernels.h"

#include <hwy/foreach_target.h>
#include <hwy/highway.h>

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

}  // namespace HWY_NAMESPACE
}  // namespace erp
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace erp {

HWY_EXPORT(InterpolateRow);
HWY_EXPORT(SampleRow);

void interpolate_row(const float* in, const int* index, const float* frac, float* out,
                     std::size_t n) {
  HWY_DYNAMIC_DISPATCH(InterpolateRow)(in, index, frac, out, n);
}

std::size_t sample_row(const float* top, const float* bottom, float fy, float scale,
                       const float* lo, const float* hi, int ranges, float* value, int* visible,
                       std::size_t n) {
  return HWY_DYNAMIC_DISPATCH(SampleRow)(top, bottom, fy, scale, lo, hi, ranges, value, visible, n);
}

}  // namespace erp
#endif
