#pragma once
// Shader/classifier: the transfer-function table turns a sample into RGBA; Phong shading from
// the interpolated central-difference gradient scales the colour through a reflectance table
// indexed by |N.L|; the result leaves premultiplied in the accumulator format.

#include <cstdint>

#include "erp/formats.h"
#include "erp_fixed.h"
#include "hls_stream.h"

namespace erp::hw {

constexpr int kMaxTableEntries = 1 << 16;        // 2^voxel_bits, voxel_bits <= 16
constexpr int kMaxReflectanceEntries = 1 << 14;  // 2^normal_bits, normal_bits <= 14
constexpr int kLightFracBits = 14;               // light vector, Q1.14
constexpr int kAnisotropyFracBits = 15;          // per-axis gradient scale, Q1.15

// Premultiplied RGBA in accum_bits unsigned fraction (full scale 2^accum_bits - 1).
struct Rgba16 {
  std::uint32_t r = 0, g = 0, b = 0, a = 0;
};

struct ShaderTables {
  std::uint16_t rgba[kMaxTableEntries][4];               // colour_bits RGB, alpha_bits A
  std::uint16_t reflectance[kMaxReflectanceEntries][2];  // shade, highlight: reflectance_bits
};

struct ShaderRegisters {
  std::int32_t light[3] = {0, 0, 0};       // unit headlight in the render frame, Q1.14
  std::int32_t anisotropy[3] = {0, 0, 0};  // min spacing / axis spacing, Q1.15
  // The scaled gradient length (gradient_frac_bits units) above which shading is at full
  // strength, as its reciprocal: below it the sample fades towards "facing the light" in
  // proportion to the length. Mantissa in bits 24:0, shift in bits 39:32 (fade_reciprocal_of).
  std::uint64_t fade_reciprocal = (1ull << 24) | (24ull << 32);  // fade_reciprocal_of(1)
  bool phong = true;
};

// 1 / fade_length as mantissa * 2^-shift, the mantissa in [2^23, 2^24] rounded to nearest: the
// shader multiplies by it where it would divide by the length (fade_length >= 1).
inline std::uint64_t fade_reciprocal_of(std::int64_t fade_length) {
  const auto length = static_cast<unsigned __int128>(fade_length < 1 ? 1 : fade_length);
  const int shift = 24 + highest_bit(static_cast<std::uint64_t>(length));
  const auto mantissa = ((static_cast<unsigned __int128>(1) << shift) + length / 2) / length;
  return static_cast<std::uint64_t>(mantissa) | (static_cast<std::uint64_t>(shift) << 32);
}
constexpr int kFadeMantissaBits = 25;
// The two fields of a fade reciprocal.
inline std::uint64_t fade_mantissa(std::uint64_t reciprocal) {
  return reciprocal & ((std::uint64_t{1} << kFadeMantissaBits) - 1);
}
inline int fade_shift(std::uint64_t reciprocal) {
  return static_cast<int>((reciprocal >> 32) & 0xFF);
}

// The gradient scaled by the per-axis anisotropy, still in gradient_frac_bits units: g * a
// rounded to the nearest unit.
inline void scaled_gradient(const std::int32_t gradient[3], const ShaderRegisters& regs,
                            std::int64_t g[3]) {
  for (int i = 0; i < 3; ++i) {
    g[i] = round_shift(static_cast<std::int64_t>(gradient[i]) * regs.anisotropy[i],
                       kAnisotropyFracBits);
  }
}

// The reciprocal square root's seeds, a ROM (the RTL builds it at elaboration from the same
// formula): entry i, for 2^(I-2) <= i < 2^I, is 2^Y / sqrt((i + 1/2) / 2^I) floored, in
// [2^Y, 2^(Y+1)), I = rsqrt_index_bits and Y = rsqrt_bits; the lowest quarter is never read.
constexpr int kMaxRsqrtEntries = 1 << 10;  // rsqrt_index_bits <= 10
inline std::uint32_t rsqrt_seed(int i, const Formats& f) {
  const int index_bits = f.rsqrt_index_bits, bits = f.rsqrt_bits;
  if (i < (1 << (index_bits - 2))) return 0;
  return static_cast<std::uint32_t>(isqrt((std::uint64_t{1} << (2 * bits + index_bits + 1)) /
                                          static_cast<std::uint64_t>(2 * i + 1)));
}
struct RsqrtSeeds {
  int index_bits = 0, bits = 0;
  std::uint32_t seed[kMaxRsqrtEntries] = {};
};
inline RsqrtSeeds make_rsqrt_seeds(const Formats& f) {
  RsqrtSeeds table;
  table.index_bits = f.rsqrt_index_bits, table.bits = f.rsqrt_bits;
  for (int i = 0; i < (1 << f.rsqrt_index_bits); ++i) table.seed[i] = rsqrt_seed(i, f);
  return table;
}
// The seeds of these formats. Synthesis builds the default formats' table once, a ROM; C
// simulation keeps the last table built, per thread (a sweep of widths changes it).
inline const RsqrtSeeds& rsqrt_seeds(const Formats& f) {
#ifdef __SYNTHESIS__
  static const RsqrtSeeds kRom = make_rsqrt_seeds(kDefaultFormats);
  (void)f;
  return kRom;
#else
  thread_local RsqrtSeeds table;
  if (table.index_bits != f.rsqrt_index_bits || table.bits != f.rsqrt_bits) {
    table = make_rsqrt_seeds(f);
  }
  return table;
#endif
}

// |N.L| and the shading strength of a scaled gradient, both as normal_bits fractions: |N.L| in
// [0, 2^n - 1] (the reflectance-table index), strength in [0, 2^n]. No square root and no
// division: the squared length L, normalised by an even power of two to u in [1/4, 1), indexes
// the seed table, one Newton step y1 = y0 (3 - u y0^2) / 2 refines 1/sqrt(u), and both terms
// are products with it (the strength through the fade length's reciprocal). Each term is
// within half an LSB of its exact value, plus 1.5 x 2^-2I + 2^-(Y-3) of it relative (the seed's
// error squared, the step's truncations) and 2^-5 LSB (the operands' truncations).
struct NormalTerms {
  std::uint32_t ndotl = 0;
  std::uint32_t strength = 0;
};
constexpr int kCosineGuardBits = 6;  // the cosine's fraction bits beyond normal_bits
constexpr int kDotGuardBits = 8;     // the dot product's bits kept below 2^-14 |g|

inline NormalTerms normal_terms(const std::int64_t g[3], const ShaderRegisters& regs,
                                const Formats& f) {
  std::uint64_t length2 = 0;
  for (int i = 0; i < 3; ++i) length2 += static_cast<std::uint64_t>(g[i] * g[i]);
  NormalTerms t;
  if (length2 == 0) return t;
  const int index_bits = f.rsqrt_index_bits, bits = f.rsqrt_bits, u_bits = bits + 2;
  // L in [4^(half-1), 4^half): u = L / 4^half with u_bits fraction bits, truncated.
  const int half = highest_bit(length2) / 2 + 1;
  const int down = 2 * half - u_bits;
  const std::uint64_t u = down >= 0 ? length2 >> down : length2 << -down;
  const std::uint64_t y0 = rsqrt_seeds(f).seed[u >> (u_bits - index_bits)];
  const std::uint64_t square = (y0 * y0) >> bits;
  const std::uint64_t product = (u * square) >> u_bits;
  const std::uint64_t y1 = (y0 * ((std::uint64_t{3} << bits) - product)) >> (bits + 1);
  // |N.L| = |g.L| / (2^14 |g|), |g| = sqrt(u) 2^half: the dot product is brought to 2^(9 - half)
  // of itself first (below 2^24), so the cosine's product stays narrow.
  std::int64_t dot = 0;
  for (int i = 0; i < 3; ++i) dot += g[i] * regs.light[i];
  if (dot < 0) dot = -dot;
  const std::uint64_t near = (static_cast<std::uint64_t>(dot) << kDotGuardBits) >> (half - 1);
  const int cosine_bits = f.normal_bits + kCosineGuardBits;
  const std::uint64_t cosine =
      (near * y1) >> (kLightFracBits + 1 + kDotGuardBits + bits - cosine_bits);
  const std::uint64_t max = static_cast<std::uint64_t>(full_scale(f.normal_bits));
  const std::uint64_t ndotl =
      (cosine * max + (std::uint64_t{1} << (cosine_bits - 1))) >> cosine_bits;
  t.ndotl = static_cast<std::uint32_t>(ndotl > max ? max : ndotl);
  // strength = |g| 2^n / fade_length: sqrt(u) = u / sqrt(u), times the fade's reciprocal.
  const std::uint64_t one = std::uint64_t{1} << f.normal_bits;
  const std::uint64_t root = (u * y1) >> u_bits;
  const std::uint64_t scaled = root * fade_mantissa(regs.fade_reciprocal);
  const int shift = fade_shift(regs.fade_reciprocal) + bits - f.normal_bits - half;
  std::uint64_t strength = one;
  if (shift > 0) {
    const int s = shift > 62 ? 62 : shift;  // scaled < 2^50: any larger shift gives 0 too
    strength = (scaled + (std::uint64_t{1} << (s - 1))) >> s;
  }
  t.strength = static_cast<std::uint32_t>(strength > one ? one : strength);
  return t;
}

// What Phong shading reads its two tables with: the normal terms, and the shade-table index
// facing = ndotl + (1 - ndotl) * (1 - strength), rounded to the nearest entry.
struct ShadingTerms {
  NormalTerms normal;
  std::uint32_t facing = 0;
};

inline ShadingTerms shading_terms(const std::int32_t gradient[3], const ShaderRegisters& regs,
                                  const Formats& f) {
  std::int64_t g[3];
  scaled_gradient(gradient, regs, g);
  ShadingTerms t;
  t.normal = normal_terms(g, regs, f);
  const std::int64_t max = full_scale(f.normal_bits);
  const std::int64_t weak = (std::int64_t{1} << f.normal_bits) - t.normal.strength;
  t.facing = static_cast<std::uint32_t>(t.normal.ndotl +
                                        round_shift((max - t.normal.ndotl) * weak, f.normal_bits));
  return t;
}

// One sample: classify, shade, premultiply. Transparent samples leave as zero at once (the
// gradient is not needed for them).
inline Rgba16 shade_sample(std::uint32_t sample, const std::int32_t gradient[3],
                           const ShaderTables& t, const ShaderRegisters& regs, const Formats& f) {
  const std::uint16_t* entry = t.rgba[sample];
  const std::int64_t alpha = entry[3];
  if (alpha == 0) return {};
  std::int64_t shade = 0, highlight = 0;
  if (regs.phong) {
    const ShadingTerms n = shading_terms(gradient, regs, f);
    shade = t.reflectance[n.facing][0];
    highlight = round_shift(std::int64_t{t.reflectance[n.normal.ndotl][1]} * n.normal.strength,
                            f.normal_bits);
  }
  const int to_accum = f.colour_bits + f.alpha_bits - f.accum_bits;
  std::int64_t c[3];
  for (int i = 0; i < 3; ++i) {
    const std::int64_t lit =
        !regs.phong ? entry[i]
                    : saturate_unsigned(round_shift(entry[i] * shade + (highlight << f.colour_bits),
                                                    f.reflectance_bits),
                                        f.colour_bits);
    c[i] = saturate_unsigned(round_shift(lit * alpha, to_accum), f.accum_bits);
  }
  Rgba16 out;
  out.r = static_cast<std::uint32_t>(c[0]);
  out.g = static_cast<std::uint32_t>(c[1]);
  out.b = static_cast<std::uint32_t>(c[2]);
  out.a = static_cast<std::uint32_t>(
      saturate_unsigned(round_shift(alpha, f.alpha_bits - f.accum_bits), f.accum_bits));
  return out;
}

struct ShaderRequest {
  std::uint16_t sample = 0;
  std::int32_t gradient[3] = {0, 0, 0};
};

// Vitis top, free-running (ap_ctrl_none) with the RTL's ports: each call is one clock. It
// writes one table entry when table_we (the RGBA table, or with table_select the reflectance
// table: shade in bits 0-15, highlight in 16-31), and shades the waiting request, if any, into
// one premultiplied RGBA.
void shader(bool table_we, bool table_select, std::uint16_t table_address, std::uint64_t table_data,
            std::int32_t light_x, std::int32_t light_y, std::int32_t light_z,
            std::int32_t anisotropy_x, std::int32_t anisotropy_y, std::int32_t anisotropy_z,
            std::uint64_t fade_reciprocal, bool phong, hls::stream<ShaderRequest>& requests,
            hls::stream<Rgba16>& colours);

// The host's upload of both tables through the top's table port, one entry a call (C
// simulation drivers of the top: its tables are the top's own static memories).
void load_shader_tables(const ShaderTables& tables);
// `count` calls of the top with the table port idle: one colour per waiting request.
void shade_through_top(const ShaderRegisters& regs, hls::stream<ShaderRequest>& requests,
                       hls::stream<Rgba16>& colours, int count);

}  // namespace erp::hw
