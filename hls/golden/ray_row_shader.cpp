// Highway compiles this file once per target (foreach_target.h) and dispatches at run time.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "hls/golden/ray_row_shader.cpp"
#include "hls/golden/ray_row_shader.h"

// clang-format off
#include <hwy/foreach_target.h>
#include <hwy/highway.h>
// clang-format on

HWY_BEFORE_NAMESPACE();
namespace erp::hw {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// round_shift() lane-wise: x / 2^s rounded half up (arithmetic shift) for s > 0, x * 2^-s else.
template <class D, class V>
V RoundShift(D d, V x, int s) {
  if (s <= 0) return hn::ShiftLeftSame(x, -s);
  return hn::ShiftRightSame(hn::Add(x, hn::Set(d, std::int64_t{1} << (s - 1))), s);
}

// saturate_unsigned() lane-wise: clamp to [0, 2^bits - 1].
template <class D, class V>
V Saturate(D d, V x, int bits) {
  return hn::Min(hn::Max(x, hn::Zero(d)), hn::Set(d, full_scale(bits)));
}

// highest_bit() lane-wise for 0 < x < 2^63: the double's exponent, less one where rounding
// carried into the next power of two.
template <class D, class V>
V HighestBit(D d, V x) {
  const hn::RebindToFloat<D> df;
  const auto one = hn::Set(d, 1);
  const auto top =
      hn::Sub(hn::ShiftRight<52>(hn::BitCast(d, hn::ConvertTo(df, x))), hn::Set(d, 1023));
  return hn::IfThenElse(hn::Gt(one << top, x), hn::Sub(top, one), top);
}

// 32-bit words of a table at the lanes' indices (the lanes hold 64-bit integers).
template <class D, class V>
V GatherWords(D d, const std::uint32_t* table, V index) {
  const hn::Rebind<std::uint32_t, D> du32;
  const hn::RebindToUnsigned<D> du;
  const hn::RebindToSigned<decltype(du32)> di32;
  const auto at = hn::BitCast(di32, hn::TruncateTo(du32, hn::BitCast(du, index)));
  return hn::BitCast(d, hn::PromoteTo(du, hn::GatherIndex(du32, table, at)));
}

// Layout: 64-bit lanes throughout, as the scalar kernel's products are 64-bit; inputs and
// outputs are 32-bit arrays, widened and narrowed at the ends. Each step is the scalar one of
// shader.h (scaled_gradient, normal_terms, shading_terms, shade_sample), in that order.
void ShadeRayRow(const ShadeBatch& batch, const ShaderTables& tables, const ShaderRegisters& regs,
                 const Formats& f, std::size_t n) {
  const hn::ScalableTag<std::int64_t> d;
  const hn::RebindToUnsigned<decltype(d)> du;
  const hn::Rebind<std::int32_t, decltype(d)> d32;
  const hn::Rebind<std::uint32_t, decltype(d)> du32;
  const std::size_t lanes = hn::Lanes(d);
  const int nb = f.normal_bits;
  const auto zero = hn::Zero(d), one = hn::Set(d, 1);
  const auto v_max = hn::Set(d, full_scale(nb)), v_full = hn::Set(d, std::int64_t{1} << nb);
  const auto low16 = hn::Set(d, 0xFFFF);
  const auto* reflectance = reinterpret_cast<const std::uint32_t*>(&tables.reflectance[0][0]);
  const auto* rgba = reinterpret_cast<const std::int64_t*>(&tables.rgba[0][0]);
  const int to_accum = f.colour_bits + f.alpha_bits - f.accum_bits;
  const int index_bits = f.rsqrt_index_bits, bits = f.rsqrt_bits, u_bits = bits + 2;
  const std::uint32_t* seeds = rsqrt_seeds(f).seed;
  const auto v_three = hn::Set(d, std::int64_t{3} << bits);
  const int cosine_bits = nb + kCosineGuardBits;
  const int cosine_shift = kLightFracBits + 1 + kDotGuardBits + bits - cosine_bits;
  const auto v_cosine_half = hn::Set(d, std::int64_t{1} << (cosine_bits - 1));
  const auto v_fade = hn::Set(d, static_cast<std::int64_t>(fade_mantissa(regs.fade_reciprocal)));
  const auto v_fade_shift = hn::Set(d, std::int64_t{fade_shift(regs.fade_reciprocal)} + bits - nb);
  std::size_t k = 0;
  for (; k + lanes <= n; k += lanes) {
    auto scaled_axis = [&](int axis) {
      const auto g = hn::PromoteTo(d, hn::LoadU(d32, batch.gradient[axis] + k));
      return RoundShift(d, hn::Mul(g, hn::Set(d, regs.anisotropy[axis])), kAnisotropyFracBits);
    };
    const auto gx = scaled_axis(0), gy = scaled_axis(1), gz = scaled_axis(2);
    // normal_terms: the squared length normalised to u in [1/4, 1), its reciprocal square
    // root from the seed table and one Newton step, and the two products with it.
    const auto length2 = hn::Add(hn::Add(hn::Mul(gx, gx), hn::Mul(gy, gy)), hn::Mul(gz, gz));
    const auto flat = hn::Eq(length2, zero);
    const auto safe = hn::IfThenElse(flat, one, length2);
    const auto half = hn::Add(hn::ShiftRight<1>(HighestBit(d, safe)), one);
    const auto down = hn::Sub(hn::ShiftLeft<1>(half), hn::Set(d, u_bits));
    const auto u = hn::IfThenElse(hn::Lt(down, zero), hn::Shl(safe, hn::Neg(down)),
                                  hn::Shr(safe, hn::Max(down, zero)));
    const auto y0 = GatherWords(d, seeds, hn::ShiftRightSame(u, u_bits - index_bits));
    const auto square = hn::ShiftRightSame(hn::Mul(y0, y0), bits);
    const auto product = hn::ShiftRightSame(hn::Mul(u, square), u_bits);
    const auto y1 = hn::ShiftRightSame(hn::Mul(y0, hn::Sub(v_three, product)), bits + 1);
    auto dot = hn::Add(
        hn::Add(hn::Mul(gx, hn::Set(d, regs.light[0])), hn::Mul(gy, hn::Set(d, regs.light[1]))),
        hn::Mul(gz, hn::Set(d, regs.light[2])));
    dot = hn::IfThenElse(hn::Lt(dot, zero), hn::Neg(dot), dot);
    const auto near = hn::Shr(hn::ShiftLeft<kDotGuardBits>(dot), hn::Sub(half, one));
    const auto cosine = hn::ShiftRightSame(hn::Mul(near, y1), cosine_shift);
    auto ndotl = hn::ShiftRightSame(hn::Add(hn::Mul(cosine, v_max), v_cosine_half), cosine_bits);
    ndotl = hn::IfThenElseZero(hn::Not(flat), hn::Min(ndotl, v_max));
    const auto root = hn::ShiftRightSame(hn::Mul(u, y1), u_bits);
    const auto scaled = hn::Mul(root, v_fade);
    const auto shift = hn::Sub(v_fade_shift, half);
    const auto clamped = hn::Min(hn::Max(shift, one), hn::Set(d, 62));
    auto strength = hn::Shr(hn::Add(scaled, hn::Shl(one, hn::Sub(clamped, one))), clamped);
    strength = hn::IfThenElse(hn::Gt(shift, zero), hn::Min(strength, v_full), v_full);
    strength = hn::IfThenElseZero(hn::Not(flat), strength);
    // shading_terms: the shade table's index.
    const auto weak = hn::Sub(v_full, strength);
    const auto facing = hn::Add(ndotl, RoundShift(d, hn::Mul(hn::Sub(v_max, ndotl), weak), nb));
    // shade_sample: the tables (a reflectance word is shade low, highlight high; an RGBA entry
    // is one 64-bit word, red lowest).
    const auto shade = hn::And(GatherWords(d, reflectance, facing), low16);
    const auto highlight_entry = hn::ShiftRight<16>(GatherWords(d, reflectance, ndotl));
    const auto highlight = RoundShift(d, hn::Mul(highlight_entry, strength), nb);
    const auto sample = hn::PromoteTo(d, hn::LoadU(d32, batch.sample + k));
    const auto entry = hn::GatherIndex(d, rgba, sample);
    const auto alpha = hn::BitCast(d, hn::ShiftRight<48>(hn::BitCast(du, entry)));
    const auto lit_highlight = hn::ShiftLeftSame(highlight, f.colour_bits);
    auto store = [&](int channel, decltype(zero) value) {
      hn::StoreU(hn::TruncateTo(du32, hn::BitCast(du, value)), du32, batch.colour[channel] + k);
    };
    for (int c = 0; c < 3; ++c) {
      const auto base = hn::And(hn::ShiftRightSame(entry, 16 * c), low16);
      const auto lit = Saturate(
          d, RoundShift(d, hn::Add(hn::Mul(base, shade), lit_highlight), f.reflectance_bits),
          f.colour_bits);
      store(c, Saturate(d, RoundShift(d, hn::Mul(lit, alpha), to_accum), f.accum_bits));
    }
    store(3, Saturate(d, RoundShift(d, alpha, f.alpha_bits - f.accum_bits), f.accum_bits));
  }
  for (; k < n; ++k) {
    const std::int32_t gradient[3] = {batch.gradient[0][k], batch.gradient[1][k],
                                      batch.gradient[2][k]};
    const Rgba16 c =
        shade_sample(static_cast<std::uint32_t>(batch.sample[k]), gradient, tables, regs, f);
    batch.colour[0][k] = c.r, batch.colour[1][k] = c.g, batch.colour[2][k] = c.b;
    batch.colour[3][k] = c.a;
  }
}

// The highest set bit alone, over arrays (for tests of its correction).
void HighestBits(const std::uint64_t* x, std::int64_t* top, std::size_t n) {
  const hn::ScalableTag<std::int64_t> d;
  const std::size_t lanes = hn::Lanes(d);
  std::size_t k = 0;
  for (; k + lanes <= n; k += lanes) {
    const auto v_x = hn::LoadU(d, reinterpret_cast<const std::int64_t*>(x + k));
    hn::StoreU(HighestBit(d, v_x), d, top + k);
  }
  // The tail through a full vector padded with harmless operands.
  constexpr std::size_t kMostLanes = 32;  // 2048-bit vectors
  std::int64_t pad_x[kMostLanes], out_top[kMostLanes];
  if (k == n || lanes > kMostLanes) return;
  for (std::size_t i = 0; i < lanes; ++i) {
    pad_x[i] = k + i < n ? static_cast<std::int64_t>(x[k + i]) : 1;
  }
  hn::StoreU(HighestBit(d, hn::LoadU(d, pad_x)), d, out_top);
  for (std::size_t i = 0; k + i < n; ++i) top[k + i] = out_top[i];
}

}  // namespace HWY_NAMESPACE
}  // namespace erp::hw
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace erp::hw {

HWY_EXPORT(ShadeRayRow);
HWY_EXPORT(HighestBits);

void shading_highest_bits(const std::uint64_t* x, std::int64_t* top, std::size_t n) {
  HWY_DYNAMIC_DISPATCH(HighestBits)(x, top, n);
}

void shade_ray_row(const ShadeBatch& batch, const ShaderTables& tables, const ShaderRegisters& regs,
                   const Formats& f, std::size_t n) {
  HWY_DYNAMIC_DISPATCH(ShadeRayRow)(batch, tables, regs, f, n);
}

}  // namespace erp::hw
#endif
