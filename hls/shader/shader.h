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
  // Scaled gradient length (gradient_frac_bits units) above which shading is at full strength;
  // below it the sample fades towards "facing the light" in proportion to the length.
  std::int64_t fade_length = 1;
  bool phong = true;
};

// The gradient scaled by the per-axis anisotropy, still in gradient_frac_bits units: g * a
// rounded to the nearest unit.
inline void scaled_gradient(const std::int32_t gradient[3], const ShaderRegisters& regs,
                            std::int64_t g[3]) {
  for (int i = 0; i < 3; ++i) {
    g[i] = round_shift(static_cast<std::int64_t>(gradient[i]) * regs.anisotropy[i],
                       kAnisotropyFracBits);
  }
}

// |N.L| and the shading strength of a scaled gradient, both as normal_bits fractions: |N.L| in
// [0, 2^n - 1] (the reflectance-table index), strength in [0, 2^n]. The gradient is normalised
// exactly: shifted up by an even amount so its squared length fills 62 bits, square-rooted,
// then divided; each result is the nearest integer to its exact value but for the square
// root's 2^-30 relative error.
struct NormalTerms {
  std::uint32_t ndotl = 0;
  std::uint32_t strength = 0;
};

inline NormalTerms normal_terms(const std::int64_t g[3], const ShaderRegisters& regs,
                                const Formats& f) {
  std::uint64_t length2 = 0;
  for (int i = 0; i < 3; ++i) length2 += static_cast<std::uint64_t>(g[i] * g[i]);
  NormalTerms t;
  if (length2 == 0) return t;
  const int top = highest_bit(length2);
  const int shift = top < 61 ? (61 - top) & ~1 : 0;
  const std::uint64_t root = isqrt(length2 << shift);  // |g| * 2^(shift/2)
  std::int64_t dot = 0;
  for (int i = 0; i < 3; ++i) dot += g[i] * regs.light[i];
  if (dot < 0) dot = -dot;
  const std::uint64_t max = static_cast<std::uint64_t>(full_scale(f.normal_bits));
  const std::uint64_t numerator = (static_cast<std::uint64_t>(dot) << (shift / 2)) * max;
  const std::uint64_t denominator = root << kLightFracBits;
  const std::uint64_t ndotl = (numerator + denominator / 2) / denominator;
  t.ndotl = static_cast<std::uint32_t>(ndotl > max ? max : ndotl);
  const std::uint64_t one = std::uint64_t{1} << f.normal_bits;
  const std::uint64_t reference = static_cast<std::uint64_t>(regs.fade_length) << (shift / 2);
  const std::uint64_t strength = ((root << f.normal_bits) + reference / 2) / reference;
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
            std::int64_t fade_length, bool phong, hls::stream<ShaderRequest>& requests,
            hls::stream<Rgba16>& colours);

// The host's upload of both tables through the top's table port, one entry a call (C
// simulation drivers of the top: its tables are the top's own static memories).
void load_shader_tables(const ShaderTables& tables);
// `count` calls of the top with the table port idle: one colour per waiting request.
void shade_through_top(const ShaderRegisters& regs, hls::stream<ShaderRequest>& requests,
                       hls::stream<Rgba16>& colours, int count);

}  // namespace erp::hw
