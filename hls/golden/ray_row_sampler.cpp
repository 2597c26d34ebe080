// Highway compiles this file once per target (foreach_target.h) and dispatches at run time.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "hls/golden/ray_row_sampler.cpp"
#include "hls/golden/ray_row_sampler.h"

// clang-format off
#include <hwy/foreach_target.h>
#include <hwy/highway.h>
// clang-format on

#include "../compositor/compositor.h"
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
                         const std::uint16_t (*rgba)[4], const AlphaRuns& runs,
                         std::int32_t* samples, std::int32_t* visible, std::size_t n) {
  std::size_t k = 0, count = 0;
  static_cast<void>(runs);    // the scalar target reads the table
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
  const hn::Rebind<std::uint16_t, decltype(du)> dh;
  const auto v_lanes = hn::Set(di, static_cast<std::int32_t>(lanes));
  for (; k + lanes <= n; k += lanes) {
    const auto tap = hn::LoadU(di, index + k);
    // Voxels i (t0, b0) and i + 1 (t1, b1) of both rows for each ray's tap i.
    auto t0 = hn::Zero(du), t1 = t0, b0 = t0, b1 = t0;
    const std::int32_t base = index[k];
    const auto offset = hn::Sub(tap, hn::Set(di, base));
    if (base >= 0 && base + static_cast<std::int32_t>(lanes) < nx &&
        hn::AllTrue(di, hn::And(hn::Gt(offset, hn::Set(di, -1)), hn::Lt(offset, v_lanes)))) {
      // Every tap within a vector of voxels from the first: two loads a row, then permutes.
      const auto at = hn::IndicesFromVec(du, hn::BitCast(du, offset));
      const std::uint16_t* bottom = top + nx;
      t0 = hn::TableLookupLanes(hn::PromoteTo(du, hn::LoadU(dh, top + base)), at);
      t1 = hn::TableLookupLanes(hn::PromoteTo(du, hn::LoadU(dh, top + base + 1)), at);
      b0 = hn::TableLookupLanes(hn::PromoteTo(du, hn::LoadU(dh, bottom + base)), at);
      b1 = hn::TableLookupLanes(hn::PromoteTo(du, hn::LoadU(dh, bottom + base + 1)), at);
    } else {
      const auto byte = hn::ShiftLeft<1>(tap);
      const auto t = hn::GatherOffset(du, top_words, byte);
      const auto b = hn::GatherOffset(du, bottom_words, byte);
      t0 = hn::And(t, low), t1 = hn::ShiftRight<16>(t);
      b0 = hn::And(b, low), b1 = hn::ShiftRight<16>(b);
    }
    const auto wx = hn::BitCast(du, hn::LoadU(di, weight + k));
    const auto wx1 = hn::Sub(v_one, wx);
    const auto row_top = hn::Add(hn::Mul(t0, wx1), hn::Mul(t1, wx));
    const auto row_bottom = hn::Add(hn::Mul(b0, wx1), hn::Mul(b1, wx));
    const auto even = hn::ShiftRightSame(
        hn::Add(hn::Add(hn::MulEven(row_top, v_wy1), hn::MulEven(row_bottom, v_wy)), half), shift);
    const auto odd_top = hn::BitCast(du, hn::ShiftRight<32>(hn::BitCast(dw, row_top)));
    const auto odd_bottom = hn::BitCast(du, hn::ShiftRight<32>(hn::BitCast(dw, row_bottom)));
    const auto odd = hn::ShiftRightSame(
        hn::Add(hn::Add(hn::MulEven(odd_top, v_wy1), hn::MulEven(odd_bottom, v_wy)), half), shift);
    const auto sample = hn::OddEven(hn::BitCast(du, hn::ShiftLeft<32>(odd)), hn::BitCast(du, even));
    hn::StoreU(hn::BitCast(di, sample), di, samples + k);
    auto live = hn::FirstN(di, 0);
    if (runs.count >= 0) {
      const auto value = hn::BitCast(di, sample);  // below 2^16: signed compares hold
      for (int r = 0; r < runs.count; ++r) {
        live = hn::Or(live, hn::And(hn::Gt(value, hn::Set(di, runs.lo[r] - 1)),
                                    hn::Lt(value, hn::Set(di, runs.hi[r] + 1))));
      }
    } else {
      // An entry is 8 bytes; the word at byte 4 holds blue (low) and alpha (high).
      const auto entry =
          hn::GatherOffset(du, alpha_words, hn::BitCast(di, hn::ShiftLeft<3>(sample)));
      live = hn::RebindMask(di, hn::Ne(hn::ShiftRight<16>(entry), hn::Zero(du)));
    }
    const auto rays = hn::Add(hn::Iota(di, 0), hn::Set(di, static_cast<std::int32_t>(k)));
    // Compress in a register and store the whole vector (count <= k leaves room): a compressing
    // store to memory is microcoded on some CPUs (AMD Zen 4), and took a tenth of the frame.
    hn::StoreU(hn::Compress(rays, live), di, visible + count);
    count += hn::CountTrue(di, live);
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

// Layout: the buffer's rays are four 32-bit words (alpha last), deinterleaved per vector. With
// accum_bits <= 16 the opacity's product and rounding fit 32 bits unsigned ((2^16) * (2^16 - 1)
// + 2^15); wider buffers take the scalar loop.
std::size_t LiveRayTaps(const std::uint32_t* in_front, const Rgba16* buffer,
                        std::uint32_t termination, const Formats& f, const std::int32_t* index,
                        const std::int32_t* weight, std::int32_t* rays, std::int32_t* live_index,
                        std::int32_t* live_weight, std::size_t n) {
  std::size_t k = 0, count = 0;
  if (f.accum_bits <= 16) {
    const hn::ScalableTag<std::uint32_t> du;
    const hn::RebindToSigned<decltype(du)> di;
    const std::size_t lanes = hn::Lanes(du);
    const auto* words = reinterpret_cast<const std::uint32_t*>(buffer);
    const auto full = hn::Set(du, 1u << f.accum_bits);
    const auto max = hn::Set(du, (1u << f.accum_bits) - 1);
    const auto half = hn::Set(du, 1u << (f.accum_bits - 1));
    const auto v_termination = hn::Set(di, static_cast<std::int32_t>(termination));
    for (; k + lanes <= n; k += lanes) {
      auto r = hn::Zero(du), g = r, b = r, a = r;
      hn::LoadInterleaved4(du, words + 4 * k, r, g, b, a);
      const auto front = hn::LoadU(du, in_front + k);
      const auto over =
          hn::ShiftRightSame(hn::Add(hn::Mul(hn::Sub(full, front), a), half), f.accum_bits);
      // Both terms are below 2^accum_bits, so the saturation is a minimum; signed compares
      // hold below 2^31.
      const auto opacity = hn::BitCast(di, hn::Min(hn::Add(front, over), max));
      const auto live = hn::Lt(opacity, v_termination);
      const auto ray = hn::Add(hn::Iota(di, 0), hn::Set(di, static_cast<std::int32_t>(k)));
      // Compressed in registers, stored whole (count <= k leaves room), as SampleRayRow does.
      hn::StoreU(hn::Compress(ray, live), di, rays + count);
      hn::StoreU(hn::Compress(hn::LoadU(di, index + k), live), di, live_index + count);
      hn::StoreU(hn::Compress(hn::LoadU(di, weight + k), live), di, live_weight + count);
      count += hn::CountTrue(di, live);
    }
  }
  for (; k < n; ++k) {
    rays[count] = static_cast<std::int32_t>(k);
    live_index[count] = index[k];
    live_weight[count] = weight[k];
    count += opacity_through(in_front[k], buffer[k].a, f) < termination;
  }
  return count;
}

}  // namespace HWY_NAMESPACE
}  // namespace erp::hw
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace erp::hw {

HWY_EXPORT(SampleRayRow);
HWY_EXPORT(LiveRayTaps);

std::size_t live_ray_taps(const std::uint32_t* in_front, const Rgba16* buffer,
                          std::uint32_t termination, const Formats& f, const std::int32_t* index,
                          const std::int32_t* weight, std::int32_t* rays, std::int32_t* live_index,
                          std::int32_t* live_weight, std::size_t n) {
  return HWY_DYNAMIC_DISPATCH(LiveRayTaps)(in_front, buffer, termination, f, index, weight, rays,
                                           live_index, live_weight, n);
}

std::size_t sample_ray_row(const std::uint16_t* top, int nx, const std::int32_t* index,
                           const std::int32_t* weight, std::int32_t wy, int weight_bits,
                           const std::uint16_t (*rgba)[4], const AlphaRuns& runs,
                           std::int32_t* samples, std::int32_t* visible, std::size_t n) {
  return HWY_DYNAMIC_DISPATCH(SampleRayRow)(top, nx, index, weight, wy, weight_bits, rgba, runs,
                                            samples, visible, n);
}

AlphaRuns alpha_runs(const std::uint16_t (*rgba)[4], int entries) {
  AlphaRuns runs;
  runs.count = 0;
  for (int i = 0; i < entries;) {
    if (rgba[i][3] == 0) {
      ++i;
      continue;
    }
    if (runs.count == AlphaRuns::kMax) return AlphaRuns{};
    runs.lo[runs.count] = i;
    while (i < entries && rgba[i][3] != 0) ++i;
    runs.hi[runs.count++] = i - 1;
  }
  return runs;
}

}  // namespace erp::hw
#endif
