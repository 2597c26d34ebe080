#pragma once
// Transparency and early-termination test, between the shader and the compositing buffer: a
// shaded sample goes on to be composited unless it is transparent (all four channels zero, so
// compositing it would change no ray) or, front to back, its ray is already opaque past the
// termination opacity (the opacity in front of the region over the ray's own part).

#include <cstdint>

#include "../compositor/compositor.h"
#include "erp/formats.h"
#include "hls_stream.h"

namespace erp::hw {

struct GateBeat {
  Rgba16 colour;               // from the shader
  std::uint32_t in_front = 0;  // front to back: the opacity in front of the region
  std::uint32_t own = 0;       // the ray's opacity in the compositing buffer
};

struct GatedColour {
  Rgba16 colour;
  bool keep = false;
};

inline bool sample_kept(const GateBeat& b, bool front_to_back, std::uint32_t termination_opacity,
                        const Formats& f) {
  const Rgba16& c = b.colour;
  const bool transparent = (c.r | c.g | c.b | c.a) == 0;
  const bool terminated =
      front_to_back && opacity_through(b.in_front, b.own, f) >= termination_opacity;
  return !transparent && !terminated;
}

// Vitis top, free-running (ap_ctrl_none) as its RTL: the colour with its verdict, one beat a
// call; the registers are plain wires.
void sample_gate(bool front_to_back, std::uint32_t termination_opacity,
                 hls::stream<GateBeat>& beats, hls::stream<GatedColour>& colours);

}  // namespace erp::hw
