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

std::size_t SampleRow(const float* top, const float* bottom, float fy, const float* alpha, int last,
                      float* value, float* opacity, int* visible, std::size_t n) {
  const hn::ScalableTag<float> d;
  const hn::RebindToSigned<decltype(d)> di;
  const std::size_t lanes = hn::Lanes(d);
  const auto vfy = hn::Set(d, fy);
  const auto vlast = hn::Set(d, static_cast<float>(last));
  const auto zero = hn::Zero(di), top_index = hn::Set(di, last - 1);
  const auto none = hn::Zero(d);
  std::size_t c = 0, count = 0;
  for (; c + lanes <= n; c += lanes) {
    const auto t0 = hn::LoadU(d, top + c);
    const auto v = hn::Add(t0, hn::Mul(vfy, hn::Sub(hn::LoadU(d, bottom + c), t0)));
    const auto f = hn::Mul(v, vlast);
    const auto i = hn::Min(hn::Max(hn::ConvertTo(di, f), zero), top_index);
    const auto t = hn::Sub(f, hn::ConvertTo(d, i));
    const auto a0 = hn::GatherIndex(d, alpha, i);
    const auto a1 = hn::GatherIndex(d, alpha + 1, i);
    const auto o = hn::Add(a0, hn::Mul(t, hn::Sub(a1, a0)));
    hn::StoreU(v, d, value + c);
    hn::StoreU(o, d, opacity + c);
    const auto columns = hn::Add(hn::Iota(di, 0), hn::Set(di, static_cast<int>(c)));
    count += hn::CompressStore(columns, hn::RebindMask(di, hn::Gt(o, none)), di, visible + count);
  }
  for (; c < n; ++c) {
    const float v = top[c] + fy * (bottom[c] - top[c]);
    const float f = v * static_cast<float>(last);
    int i = static_cast<int>(f);
    i = i < 0 ? 0 : (i > last - 1 ? last - 1 : i);
    const float t = f - static_cast<float>(i);
    value[c] = v;
    opacity[c] = alpha[i] + t * (alpha[i + 1] - alpha[i]);
    if (opacity[c] > 0) visible[count++] = static_cast<int>(c);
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

std::size_t sample_row(const float* top, const float* bottom, float fy, const float* alpha,
                       int last, float* value, float* opacity, int* visible, std::size_t n) {
  return HWY_DYNAMIC_DISPATCH(SampleRow)(top, bottom, fy, alpha, last, value, opacity, visible, n);
}

}  // namespace erp
#endif
