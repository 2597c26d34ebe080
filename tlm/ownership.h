#pragma once
// Which PE owns a ray, one rule for the structural model (tlm/pe_rays.cpp) and the burst-by-burst
// frame (tlm/staged_slice.cpp), as the RTL's ray issuer applies it (hls/rtl/ray_issuer.sv): Cube-4
// interleaving, the ray's footprint base column mod P. Inside the volume the base is clamped to
// nx - 2, as the sampler's footprint is; outside it the interleave simply continues (negative
// columns included), so that rays drifting in and out of the volume stay with their neighbours.

#include <algorithm>

#include "hls/ray_stepper/ray_stepper.h"

namespace erp::tlm_model {

inline int owning_pe(const hw::AxisPosition& x, int nx, int pes, int weight_bits) {
  int base = x.weighted >> weight_bits;  // arithmetic: floor for positions left of the volume
  if (x.in_volume) base = std::min(base, nx - 2);
  return ((base % pes) + pes) % pes;
}

}  // namespace erp::tlm_model
