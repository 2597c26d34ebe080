#pragma once
// A compositing-buffer ray as DRAM bytes: four accum_bits channels (r, g, b, a) packed from bit
// 0, in ceil(4 * accum_bits / 8) bytes, little-endian.

#include <cstdint>

#include "hls/shader/shader.h"

namespace erp::tlm_model {

inline void pack_ray(const hw::Rgba16& ray, int bits, unsigned char* out, int bytes) {
  for (int i = 0; i < bytes; ++i) out[i] = 0;
  const std::uint32_t channels[4] = {ray.r, ray.g, ray.b, ray.a};
  int at = 0;
  for (std::uint32_t v : channels) {
    for (int b = 0; b < bits; ++b, ++at) {
      if ((v >> b) & 1u) out[at / 8] = static_cast<unsigned char>(out[at / 8] | (1u << (at % 8)));
    }
  }
}

inline hw::Rgba16 unpack_ray(const unsigned char* in, int bits) {
  std::uint32_t channels[4] = {0, 0, 0, 0};
  int at = 0;
  for (std::uint32_t& v : channels) {
    for (int b = 0; b < bits; ++b, ++at) {
      if ((in[at / 8] >> (at % 8)) & 1u) v |= 1u << b;
    }
  }
  return {channels[0], channels[1], channels[2], channels[3]};
}

}  // namespace erp::tlm_model
