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

// Front to back: acc += (1 - acc.a) * sample, per channel.
inline Rgba16 composite_f2b(const Rgba16& acc, const Rgba16& s, const Formats& f) {
  return composite_b2f(s, acc, f);  // acc in front of the sample: the same "over"
}

// Opacity of a ray that has `front` in front of `own`: front + (1 - front) * own.
inline std::uint32_t opacity_through(std::uint32_t front, std::uint32_t own, const Formats& f) {
  const std::int64_t through = (std::int64_t{1} << f.accum_bits) - front;
  return static_cast<std::uint32_t>(
      saturate_unsigned(front + round_shift(through * own, f.accum_bits), f.accum_bits));
}

struct CompositorBeat {
  Rgba16 sample;
  Rgba16 partial;  // the ray's value in the compositing buffer
};

// Vitis top (back to front): the updated ray of one beat. Free-running (ap_ctrl_none), as the
// RTL is: it has only its two streams, and each call is one beat.
void compositor(hls::stream<CompositorBeat>& beats, hls::stream<Rgba16>& rays);

}  // namespace erp::hw
