// Shader C simulation: random tables, samples and gradients (zero, tiny, huge, axis-aligned)
// against the shading specification written out independently: 128-bit integers, a Newton
// square root, and long-double round-half-up.
#include <cmath>
#include <memory>
#include <vector>

#include "erp_tb.h"
#include "shader.h"

using namespace erp::hw;

namespace {

using i128 = __int128;

long double round_half_up(long double x) { return std::floor(x + 0.5L); }

std::uint64_t floor_sqrt(std::uint64_t m) {
  std::uint64_t r = static_cast<std::uint64_t>(std::sqrt(static_cast<long double>(m)));
  while (static_cast<i128>(r) * r > m) --r;
  while (static_cast<i128>(r + 1) * (r + 1) <= m) ++r;
  return r;
}

Rgba16 reference(std::uint32_t sample, const std::int32_t g[3], const ShaderTables& t,
                 const ShaderRegisters& regs, const Formats& f) {
  const std::uint16_t* e = t.rgba[sample];
  if (e[3] == 0) return {};
  long double shade = 0, highlight = 0;
  const bool unit = !regs.phong;
  if (regs.phong) {
    i128 gs[3], m = 0;
    for (int i = 0; i < 3; ++i) {
      gs[i] = static_cast<i128>(round_half_up(static_cast<long double>(g[i]) * regs.anisotropy[i] /
                                              std::ldexp(1.0L, kAnisotropyFracBits)));
      m += gs[i] * gs[i];
    }
    const i128 full = (static_cast<i128>(1) << f.normal_bits) - 1;
    i128 ndotl = 0, strength = 0;
    if (m != 0) {
      int s = 0;
      while ((m << (s + 2)) < (static_cast<i128>(1) << 62)) s += 2;
      const std::uint64_t root = floor_sqrt(static_cast<std::uint64_t>(m << s));
      i128 dot = 0;
      for (int i = 0; i < 3; ++i) dot += gs[i] * regs.light[i];
      if (dot < 0) dot = -dot;
      const i128 num = (dot << (s / 2)) * full;
      const i128 den = static_cast<i128>(root) << kLightFracBits;
      ndotl = std::min((2 * num + den) / (2 * den), full);
      const i128 ref = static_cast<i128>(regs.fade_length) << (s / 2);
      strength =
          std::min((2 * (static_cast<i128>(root) << f.normal_bits) + ref) / (2 * ref), full + 1);
    }
    const i128 facing =
        ndotl + static_cast<i128>(
                    round_half_up(static_cast<long double>((full - ndotl) * (full + 1 - strength)) /
                                  std::ldexp(1.0L, f.normal_bits)));
    shade = t.reflectance[static_cast<int>(facing)][0];
    highlight = round_half_up(static_cast<long double>(t.reflectance[static_cast<int>(ndotl)][1]) *
                              static_cast<long double>(strength) / std::ldexp(1.0L, f.normal_bits));
  }
  const long double cmax = std::ldexp(1.0L, f.colour_bits) - 1;
  const long double amax = std::ldexp(1.0L, f.accum_bits) - 1;
  auto clamp = [](long double x, long double hi) { return x < 0 ? 0 : (x > hi ? hi : x); };
  std::uint32_t out[4];
  for (int i = 0; i < 3; ++i) {
    const long double lit =
        unit ? e[i]
             : clamp(round_half_up((e[i] * shade + highlight * std::ldexp(1.0L, f.colour_bits)) /
                                   std::ldexp(1.0L, f.reflectance_bits)),
                     cmax);
    out[i] = static_cast<std::uint32_t>(clamp(
        round_half_up(lit * e[3] / std::ldexp(1.0L, f.colour_bits + f.alpha_bits - f.accum_bits)),
        amax));
  }
  out[3] = static_cast<std::uint32_t>(
      clamp(round_half_up(e[3] / std::ldexp(1.0L, f.alpha_bits - f.accum_bits)), amax));
  return {out[0], out[1], out[2], out[3]};
}

}  // namespace

int main() {
  erp::tb::Bench bench("shader");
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
    regs.fade_length = trial % 4 == 0 ? 1 : bench.uniform(1, 1 << 16);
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
    shader(*tables, regs, requests, colours, count);
    for (const ShaderRequest& r : sent) {
      const Rgba16 got = colours.read();
      const Rgba16 want = reference(r.sample, r.gradient, *tables, regs, f);
      bench.check(got.r == want.r && got.g == want.g && got.b == want.b && got.a == want.a,
                  "sample " + std::to_string(r.sample) + " gradient (" +
                      std::to_string(r.gradient[0]) + "," + std::to_string(r.gradient[1]) + "," +
                      std::to_string(r.gradient[2]) + "): got " + std::to_string(got.r) + "," +
                      std::to_string(got.g) + "," + std::to_string(got.b) + "," +
                      std::to_string(got.a) + " expected " + std::to_string(want.r) + "," +
                      std::to_string(want.g) + "," + std::to_string(want.b) + "," +
                      std::to_string(want.a));
    }
  }
  return bench.finish();
}
