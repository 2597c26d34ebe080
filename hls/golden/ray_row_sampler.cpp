// Highway compiles this file once per target (foreach_target.h) and dispatches at run time.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "hls/golden/ray_row_sampler.cpp"
#include "hls/golden/ray_row_sampler.h"

// clang-format off
#include <hwy/foreach_target.h>
#include <hwy/highway.h>
// clang-format on

#include "../sampler/sampler.h"

HWY_BEFORE_NAMESPACE();
namespace erp::hw {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Layout: the rays' taps as two arrays (voxel index, x weight); one 32-bit gather at byte 2i
// of a voxel row fetches voxels i (low half) and i + 1 (high half) together. Along x the sums
// fit 32 bits unsigned ((2^16 - 1) * 2^16 at most); along y they need 64 (2^48), taken as
// products of the even lanes and, shifted down, of the odd ones.
std::size_t SampleRayRow(const std::uint16_t* top, int nx, const std::int32_t* index,
                         const std::int32_t* weight, std::int32_t wy, int weight_bits,
                         const std::uint16_t (*rgba)[4], std::int32_t* samples,
                         std::int32_t* visible, std::size_t n) {
  std::size_t k = 0, count = 0;
#if HWY_TARGET != HWY_SCALAR  // one lane cannot be split into even and odd halves
  const hn::ScalableTag<std::uint32_t> du;
  const hn::RebindToSigned<decltype(du)> di;
  const hn::RepartitionToWide<decltype(du)> dw;
  const std::size_t lanes = hn::Lanes(du);
  // Unaligned 32-bit words of 16-bit storage, read by gathers only (byte offsets).
  const auto* top_words = reinterpret_cast<const std::uint32_t*>(top);
  const auto* bottom_words = reinterpret_cast<const std::uint32_t*>(top + nx);
  const auto* alpha_words = reinterpret_cast<const std::uint32_t*>(&rgba[0][2]);
  const std::uint32_t one = 1u << weight_bits;
  const auto v_one = hn::Set(du, one);
  const auto v_wy = hn::Set(du, static_cast<std::uint32_t>(wy));
  const auto v_wy1 = hn::Set(du, one - static_cast<std::uint32_t>(wy));
  const auto low = hn::Set(du, 0xFFFFu);
  const auto half = hn::Set(dw, std::uint64_t{1} << (2 * weight_bits - 1));
  const int shift = 2 * weight_bits;
  for (; k + lanes <= n; k += lanes) {
    const auto byte = hn::ShiftLeft<1>(hn::LoadU(di, index + k));
    const auto t = hn::GatherOffset(du, top_words, byte);
    const auto b = hn::GatherOffset(du, bottom_words, byte);
    const auto wx = hn::BitCast(du, hn::LoadU(di, weight + k));
    const auto wx1 = hn::Sub(v_one, wx);
    const auto row_top = hn::Add(hn::Mul(hn::And(t, low), wx1), hn::Mul(hn::ShiftRight<16>(t), wx));
    const auto row_bottom =
        hn::Add(hn::Mul(hn::And(b, low), wx1), hn::Mul(hn::ShiftRight<16>(b), wx));
    const auto even = hn::ShiftRightSame(
        hn::Add(hn::Add(hn::MulEven(row_top, v_wy1), hn::MulEven(row_bottom, v_wy)), half), shift);
    const auto odd_top = hn::BitCast(du, hn::ShiftRight<32>(hn::BitCast(dw, row_top)));
    const auto odd_bottom = hn::BitCast(du, hn::ShiftRight<32>(hn::BitCast(dw, row_bottom)));
    const auto odd = hn::ShiftRightSame(
        hn::Add(hn::Add(hn::MulEven(odd_top, v_wy1), hn::MulEven(odd_bottom, v_wy)), half), shift);
    const auto sample = hn::OddEven(hn::BitCast(du, hn::ShiftLeft<32>(odd)), hn::BitCast(du, even));
    hn::StoreU(hn::BitCast(di, sample), di, samples + k);
    // An entry is 8 bytes; the word at byte 4 holds blue (low) and alpha (high).
    const auto entry = hn::GatherOffset(du, alpha_words, hn::BitCast(di, hn::ShiftLeft<3>(sample)));
    const auto live = hn::Ne(hn::ShiftRight<16>(entry), hn::Zero(du));
    const auto rays = hn::Add(hn::Iota(di, 0), hn::Set(di, static_cast<std::int32_t>(k)));
    count += hn::CompressStore(rays, hn::RebindMask(di, live), di, visible + count);
  }
#endif
  const Formats f = [&] {
    Formats g = kDefaultFormats;
    g.weight_bits = weight_bits;
    return g;
  }();
  for (; k < n; ++k) {
    const std::uint16_t* at = top + index[k];
    const std::uint32_t s = sample_voxels(at[0], at[1], at[nx], at[nx + 1], weight[k], wy, f);
    samples[k] = static_cast<std::int32_t>(s);
    visible[count] = static_cast<std::int32_t>(k);
    count += rgba[s][3] != 0;
  }
  return count;
}

}  // namespace HWY_NAMESPACE
}  // namespace erp::hw
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace erp::hw {

HWY_EXPORT(SampleRayRow);

std::size_t sample_ray_row(const std::uint16_t* top, int nx, const std::int32_t* index,
                           const std::int32_t* weight, std::int32_t wy, int weight_bits,
                           const std::uint16_t (*rgba)[4], std::int32_t* samples,
                           std::int32_t* visible, std::size_t n) {
  return HWY_DYNAMIC_DISPATCH(SampleRayRow)(top, nx, index, weight, wy, weight_bits, rgba, samples,
                                            visible, n);
}

}  // namespace erp::hw
#endif
