#pragma once
// How each kernel's AXI4-Stream beats lie on its TDATA pins: fields packed back to back from bit
// 0, as Vitis lays out a struct on a stream. The benches and the co-simulation transactors
// share these, so both speak the same layout as hls/rtl/.

#include <cstdint>
#include <vector>

#include "hls/compositor/compositor.h"
#include "hls/gradient_unit/gradient_unit.h"
#include "hls/ray_stepper/ray_stepper.h"
#include "hls/resampler/resampler.h"
#include "hls/sample_gate/sample_gate.h"
#include "hls/sampler/sampler.h"
#include "hls/shader/shader.h"

namespace erp::rtl {

using Words = std::vector<std::uint32_t>;

// Packs `values`, `bits` wide each, first value in the low bits.
inline Words pack(const std::vector<std::uint32_t>& values, int bits) {
  Words words((values.size() * bits + 31) / 32 + 1, 0);
  for (std::size_t i = 0; i < values.size(); ++i) {
    for (int b = 0; b < bits; ++b) {
      if ((values[i] >> b) & 1u) {
        const std::size_t at = i * bits + b;
        words[at / 32] |= 1u << (at % 32);
      }
    }
  }
  return words;
}

// Field `index` of `bits` each.
inline std::uint32_t field(const Words& words, int index, int bits) {
  std::uint32_t v = 0;
  for (int b = 0; b < bits; ++b) {
    const std::size_t at = static_cast<std::size_t>(index) * bits + b;
    if (at / 32 < words.size() && ((words[at / 32] >> (at % 32)) & 1u)) v |= 1u << b;
  }
  return v;
}

inline Words pack_rgba(const hw::Rgba16& c, int bits) { return pack({c.r, c.g, c.b, c.a}, bits); }
inline hw::Rgba16 unpack_rgba(const Words& w, int bits) {
  return {field(w, 0, bits), field(w, 1, bits), field(w, 2, bits), field(w, 3, bits)};
}

// Gradient unit: before x, y, z, after x, y, z (voxel_bits each), then the three border bits;
// out, gx, gy, gz as 32-bit words.
inline Words pack_gradient_neighbours(const hw::GradientNeighbours& n, int voxel_bits) {
  Words w =
      pack({n.before[0], n.before[1], n.before[2], n.after[0], n.after[1], n.after[2]}, voxel_bits);
  for (int a = 0; a < 3; ++a) {
    if (n.border[a]) w[(6 * voxel_bits + a) / 32] |= 1u << ((6 * voxel_bits + a) % 32);
  }
  return w;
}
inline Words pack_voxel_gradient(const hw::VoxelGradient& g) {
  return {static_cast<std::uint32_t>(g.g[0]), static_cast<std::uint32_t>(g.g[1]),
          static_cast<std::uint32_t>(g.g[2])};
}

// Sample gate: colour r, g, b, a, the opacity in front, the ray's own (accum bits each); out,
// the colour and then the keep bit.
inline Words pack_gate_beat(const hw::GateBeat& b, int bits) {
  return pack({b.colour.r, b.colour.g, b.colour.b, b.colour.a, b.in_front, b.own}, bits);
}
inline Words pack_gated_colour(const hw::GatedColour& c, int bits) {
  return pack({c.colour.r, c.colour.g, c.colour.b, c.colour.a, c.keep ? 1u : 0u}, bits);
}

// Compositor: sample r, g, b, a, then partial r, g, b, a.
inline Words pack_compositor_beat(const hw::CompositorBeat& b, int bits) {
  return pack({b.sample.r, b.sample.g, b.sample.b, b.sample.a, b.partial.r, b.partial.g,
               b.partial.b, b.partial.a},
              bits);
}

// Resampler: the nine taps row by row, each r, g, b, a.
inline Words pack_merge_window(const hw::MergeWindow& w, int bits) {
  std::vector<std::uint32_t> fields;
  for (const auto& tap : w.tap) fields.insert(fields.end(), {tap.r, tap.g, tap.b, tap.a});
  return pack(fields, bits);
}

// Shader: the 16-bit sample, then each 32-bit gradient component as two 16-bit halves.
inline Words pack_shader_request(const hw::ShaderRequest& q) {
  std::vector<std::uint32_t> halves{q.sample};
  for (int c = 0; c < 3; ++c) {
    const auto g = static_cast<std::uint32_t>(q.gradient[c]);
    halves.push_back(g & 0xffffu);
    halves.push_back(g >> 16);
  }
  return pack(halves, 16);
}

// Sampler: x position in the low 32 bits, y above.
inline Words pack_sampler_request(const hw::SamplerRequest& q) {
  return {static_cast<std::uint32_t>(q.x_weighted), static_cast<std::uint32_t>(q.y_weighted)};
}

// Ray stepper: the weighted position in the low 32 bits, the in-volume flag at bit 32.
inline hw::AxisPosition unpack_position(const Words& w) {
  hw::AxisPosition p;
  p.weighted = static_cast<std::int32_t>(w[0]);
  p.in_volume = w.size() > 1 && (w[1] & 1u);
  return p;
}

// The shader's tables as writes on its table port, one entry per clock: the RGBA table
// ({a, b, g, r} x 16 bits), then the reflectance table ({highlight, shade} x 16 bits).
struct TableWrite {
  bool reflectance;
  int address;
  std::uint64_t data;
};
inline std::vector<TableWrite> shader_table_writes(const hw::ShaderTables& t) {
  const hw::Formats& f = hw::kDefaultFormats;
  std::vector<TableWrite> writes;
  for (int i = 0; i < (1 << f.voxel_bits); ++i) {
    writes.push_back({false, i,
                      std::uint64_t{t.rgba[i][0]} | (std::uint64_t{t.rgba[i][1]} << 16) |
                          (std::uint64_t{t.rgba[i][2]} << 32) |
                          (std::uint64_t{t.rgba[i][3]} << 48)});
  }
  for (int i = 0; i < (1 << f.normal_bits); ++i) {
    writes.push_back(
        {true, i, std::uint64_t{t.reflectance[i][0]} | (std::uint64_t{t.reflectance[i][1]} << 16)});
  }
  return writes;
}

}  // namespace erp::rtl
