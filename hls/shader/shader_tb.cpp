// Shader C simulation: random tables, samples and gradients (zero, tiny, huge, axis-aligned).
// Two checks per request:
// - the Vitis top streams exactly what shade_sample() computes (bit for bit);
// - every quantity the kernel rounds is within the bound it promises of the exact value of its
//   definition, computed in rationals from that stage's own inputs: the scaled gradient, the
//   table index and strength of the normal terms (nearest integer but for the reciprocal square
//   root's error, normal_slack), the shade-table index (1/2), and the premultiplied colour
//   (1/2 LSB, plus the lit colour's two roundings scaled by alpha) and alpha (1/2).
#include <cmath>
#include <memory>
#include <vector>

#include "erp_exact.h"
#include "erp_tb.h"
#include "shader.h"

using namespace erp::hw;
using erp::tb::Exact;
using erp::tb::i128;

namespace {

const Exact kHalf = Exact::ratio(1, 2);
// The normal terms' promise (shader.h): within half an LSB of the exact value, plus 2^-5 LSB,
// plus 1.5 x 2^-2I + 2^-(Y-3) of the value relative (and the fade reciprocal's 2^-24). A clamp
// at the top (|N.L| at 2^n - 1, the strength at 2^n) waives the side above it.
double normal_slack(const Formats& f) {
  return 1.5 * std::ldexp(1.0, -2 * f.rsqrt_index_bits) + std::ldexp(1.0, 3 - f.rsqrt_bits) +
         std::ldexp(1.0, -23);
}
bool near_value(i128 q, bool clamped_high, long double exact, const Formats& f) {
  const long double bound = 0.5L + 1.0L / 32 + exact * normal_slack(f);
  const long double got = static_cast<long double>(q);
  return (clamped_high || exact <= got + bound) && got <= exact + bound;
}

struct Tally {
  erp::tb::Bench& bench;
  void check(bool ok, const std::string& what, const ShaderRequest& r) {
    bench.check(ok, what + " for sample " + std::to_string(r.sample) + ", gradient (" +
                        std::to_string(r.gradient[0]) + "," + std::to_string(r.gradient[1]) + "," +
                        std::to_string(r.gradient[2]) + ")");
  }
};

// Every rounded quantity of one request against its exact definition.
void check_bounds(const ShaderRequest& q, const Rgba16& got, const ShaderTables& t,
                  const ShaderRegisters& regs, std::int64_t fade_length, const Formats& f,
                  Tally& tally) {
  const std::uint16_t* e = t.rgba[q.sample];
  const i128 alpha = e[3];
  const int n = f.normal_bits;
  const i128 one_n = static_cast<i128>(1) << n, max_n = one_n - 1;
  std::uint32_t shade = 0, highlight_entry = 0, strength = 0;
  if (regs.phong && alpha != 0) {
    // The scaled gradient: g * anisotropy / 2^15, to the nearest unit.
    std::int64_t g[3];
    scaled_gradient(q.gradient, regs, g);
    for (int i = 0; i < 3; ++i) {
      const Exact exact =
          Exact::scaled(static_cast<i128>(q.gradient[i]) * regs.anisotropy[i], kAnisotropyFracBits);
      tally.check(erp::tb::within(g[i], exact, kHalf), "scaled gradient", q);
    }
    // |N.L| = |g.L| / (|g| |L|) as an n-bit fraction of 2^n - 1, |L| = 2^14; the strength
    // |g| / fade_length as a fraction of 2^n (exact enough in long double: the slack is 2^-5).
    const ShadingTerms terms = shading_terms(q.gradient, regs, f);
    i128 m = 0, dot = 0;
    for (int i = 0; i < 3; ++i) m += static_cast<i128>(g[i]) * g[i], dot += g[i] * regs.light[i];
    if (dot < 0) dot = -dot;
    if (m == 0) {
      tally.check(terms.normal.ndotl == 0 && terms.normal.strength == 0, "no gradient: no terms",
                  q);
    } else {
      const long double length = std::sqrt(static_cast<long double>(m));
      tally.check(near_value(terms.normal.ndotl, terms.normal.ndotl == max_n,
                             static_cast<long double>(dot * max_n) /
                                 (std::ldexp(1.0L, kLightFracBits) * length),
                             f),
                  "|N.L| index " + std::to_string(terms.normal.ndotl), q);
      tally.check(
          near_value(
              terms.normal.strength, terms.normal.strength == one_n,
              static_cast<long double>(one_n) * length / static_cast<long double>(fade_length), f),
          "strength " + std::to_string(terms.normal.strength), q);
    }
    // facing = ndotl + (1 - ndotl)(1 - strength), from the kernel's terms, to the nearest entry.
    const Exact facing =
        Exact::of(terms.normal.ndotl) +
        Exact::of(max_n - terms.normal.ndotl) * Exact::ratio(one_n - terms.normal.strength, one_n);
    tally.check(erp::tb::within(terms.facing, facing, kHalf), "facing index", q);
    shade = t.reflectance[terms.facing][0];
    highlight_entry = t.reflectance[terms.normal.ndotl][1];
    strength = terms.normal.strength;
  }
  // Colour: lit = entry * shade + highlight * strength (fractions of 2^r and 2^n), saturated to
  // colour_bits, then premultiplied by alpha into accum_bits, saturated.
  const int c = f.colour_bits, r = f.reflectance_bits;
  const Exact colour_max = Exact::of((static_cast<i128>(1) << c) - 1);
  const Exact accum_max = Exact::of((static_cast<i128>(1) << f.accum_bits) - 1);
  const Exact to_accum = Exact::scaled(alpha, c + f.alpha_bits - f.accum_bits);
  // Phong rounds the highlight, then the lit colour: 2^(c-r)/2 + 1/2 colour LSB, times alpha.
  const Exact colour_bound =
      regs.phong
          ? kHalf + (Exact::ratio(static_cast<i128>(1) << c, static_cast<i128>(2) << r) + kHalf) *
                        to_accum
          : kHalf;
  const std::uint32_t channels[3] = {got.r, got.g, got.b};
  for (int i = 0; i < 3; ++i) {
    Exact lit = Exact::of(e[i]);
    if (regs.phong) {
      lit = Exact::scaled(static_cast<i128>(e[i]) * shade, r) +
            Exact::scaled(static_cast<i128>(highlight_entry) * strength, r + n - c);
      lit = erp::tb::clamp(lit, Exact::of(0), colour_max);
    }
    const Exact exact =
        alpha == 0 ? Exact::of(0) : erp::tb::clamp(lit * to_accum, Exact::of(0), accum_max);
    tally.check(erp::tb::within(channels[i], exact, colour_bound),
                "colour " + std::to_string(channels[i]) + " vs exact " +
                    std::to_string(erp::tb::approx(exact)),
                q);
  }
  const Exact exact_alpha =
      erp::tb::clamp(Exact::scaled(alpha << f.accum_bits, f.alpha_bits), Exact::of(0), accum_max);
  tally.check(erp::tb::within(got.a, exact_alpha, kHalf), "alpha", q);
}

}  // namespace

int main() {
  erp::tb::Bench bench("shader");
  Tally tally{bench};
  const Formats& f = kDefaultFormats;
  auto tables = std::make_unique<ShaderTables>();
  for (int i = 0; i < (1 << f.voxel_bits); ++i) {
    for (int c = 0; c < 3; ++c)
      tables->rgba[i][c] = static_cast<std::uint16_t>(bench.uniform(0, (1 << f.colour_bits) - 1));
    const int kind = static_cast<int>(bench.uniform(0, 3));
    tables->rgba[i][3] = static_cast<std::uint16_t>(
        kind == 0
            ? 0
            : (kind == 1 ? (1 << f.alpha_bits) - 1 : bench.uniform(0, (1 << f.alpha_bits) - 1)));
  }
  for (int i = 0; i < (1 << f.normal_bits); ++i) {
    tables->reflectance[i][0] =
        static_cast<std::uint16_t>(bench.uniform(0, (1 << f.reflectance_bits) - 1));
    tables->reflectance[i][1] =
        static_cast<std::uint16_t>(bench.uniform(0, (1 << f.reflectance_bits) - 1));
  }
  // The top's tables are loaded through its write port, an entry a call, as the host does; a
  // write with no request waiting must not produce a colour.
  load_shader_tables(*tables);
  {
    hls::stream<ShaderRequest> none("none");
    hls::stream<Rgba16> colours("colours");
    shader(true, false, 0, 0x0123456789abcdefull, 0, 0, 0, 0, 0, 0, 1, true, none, colours);
    bench.check(colours.empty(), "a table write with no request produced a colour");
    std::uint64_t entry = 0;
    for (int c = 0; c < 4; ++c) entry |= std::uint64_t{tables->rgba[0][c]} << (16 * c);
    shader(true, false, 0, entry, 0, 0, 0, 0, 0, 0, 1, true, none, colours);  // put it back
  }
  for (int trial = 0; trial < 40; ++trial) {
    ShaderRegisters regs;
    const double theta = bench.real(0, M_PI), phi = bench.real(0, 2 * M_PI);
    const double l[3] = {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                         std::cos(theta)};
    for (int i = 0; i < 3; ++i) {
      regs.light[i] = static_cast<std::int32_t>(std::lround(l[i] * (1 << kLightFracBits)));
      regs.anisotropy[i] = static_cast<std::int32_t>(
          trial % 3 == 0 ? (1 << kAnisotropyFracBits)
                         : bench.uniform(1 << 12, 1 << kAnisotropyFracBits));
    }
    const std::int64_t fade_length = trial % 4 == 0 ? 1 : bench.uniform(1, 1 << 16);
    regs.fade_reciprocal = fade_reciprocal_of(fade_length);
    regs.phong = trial % 5 != 4;
    hls::stream<ShaderRequest> requests("requests");
    hls::stream<Rgba16> colours("colours");
    std::vector<ShaderRequest> sent;
    const int count = 3000;
    const int gmax = (2 << f.voxel_bits) << f.gradient_frac_bits;  // 2 * full-scale difference
    for (int i = 0; i < count; ++i) {
      ShaderRequest r;
      r.sample = static_cast<std::uint16_t>(bench.uniform(0, (1 << f.voxel_bits) - 1));
      const int kind = static_cast<int>(bench.uniform(0, 5));
      for (int c = 0; c < 3; ++c) {
        r.gradient[c] =
            static_cast<std::int32_t>(kind == 0   ? 0
                                      : kind == 1 ? bench.uniform(-2, 2)
                                      : kind == 2 ? (c == i % 3 ? bench.uniform(-gmax, gmax) : 0)
                                                  : bench.uniform(-gmax, gmax));
      }
      requests.write(r);
      sent.push_back(r);
    }
    shade_through_top(regs, requests, colours, count);
    for (const ShaderRequest& r : sent) {
      const Rgba16 got = colours.read();
      const Rgba16 want = shade_sample(r.sample, r.gradient, *tables, regs, f);
      tally.check(got.r == want.r && got.g == want.g && got.b == want.b && got.a == want.a,
                  "top differs from shade_sample()", r);
      check_bounds(r, got, *tables, regs, fade_length, f, tally);
    }
  }
  return bench.finish();
}
