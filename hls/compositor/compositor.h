#pragma once
// Compositor: back-to-front "over" (the sample in front of the partial ray) and front-to-back
// accumulation behind the ray's opacity, in accum_bits with explicit rounding and saturation.

#include <cstdint>

#include "../shader/shader.h"
#include "erp/formats.h"
#include "erp_fixed.h"
#include "hls_stream.h"

namespace erp::hw {

// acc = sample + (1 - sample.a) * acc, per channel; 1 is 2^accum_bits.
inline Rgba16 composite_b2f(const Rgba16& acc, const Rgba16& s, const Formats& f) {
  const std::int64_t through = (std::int64_t{1} << f.accum_bits) - s.a;
  auto over = [&](std::uint32_t front, std::uint32_t back) {
    return static_cast<std::uint32_t>(
        saturate_unsigned(front + round_shift(through * back, f.accum_bits), f.accum_bits));
  };
  return {over(s.r, acc.r), over(s.g, acc.g), over(s.b, acc.b), over(s.a, acc.a)};
}

// acc += (1 - opacity) * sample and opacity += (1 - opacity) * sample.a.
inline void composite_f2b(Rgba16& acc, std::uint32_t& opacity, const Rgba16& s, const Formats& f) {
  const std::int64_t through = (std::int64_t{1} << f.accum_bits) - opacity;
  auto add = [&](std::uint32_t sum, std::uint32_t value) {
    return static_cast<std::uint32_t>(
        saturate_unsigned(sum + round_shift(through * value, f.accum_bits), f.accum_bits));
  };
  acc = {add(acc.r, s.r), add(acc.g, s.g), add(acc.b, s.b), add(acc.a, s.a)};
  opacity = add(opacity, s.a);
}

struct CompositorBeat {
  Rgba16 sample;
  Rgba16 partial;  // the ray's value in the compositing buffer
};

// Vitis top (back to front): the updated ray per beat.
void compositor(hls::stream<CompositorBeat>& beats, hls::stream<Rgba16>& rays, int count);

}  // namespace erp::hw
