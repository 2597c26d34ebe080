#include "shader.h"

namespace erp::hw {

void shader(bool table_we, bool table_select, std::uint16_t table_address, std::uint64_t table_data,
            std::int32_t light_x, std::int32_t light_y, std::int32_t light_z,
            std::int32_t anisotropy_x, std::int32_t anisotropy_y, std::int32_t anisotropy_z,
            std::uint64_t fade_reciprocal, bool phong, hls::stream<ShaderRequest>& requests,
            hls::stream<Rgba16>& colours) {
  // clang-format off
#pragma HLS INTERFACE mode=ap_none port=table_we
#pragma HLS INTERFACE mode=ap_none port=table_select
#pragma HLS INTERFACE mode=ap_none port=table_address
#pragma HLS INTERFACE mode=ap_none port=table_data
#pragma HLS INTERFACE mode=ap_none port=light_x
#pragma HLS INTERFACE mode=ap_none port=light_y
#pragma HLS INTERFACE mode=ap_none port=light_z
#pragma HLS INTERFACE mode=ap_none port=anisotropy_x
#pragma HLS INTERFACE mode=ap_none port=anisotropy_y
#pragma HLS INTERFACE mode=ap_none port=anisotropy_z
#pragma HLS INTERFACE mode=ap_none port=fade_reciprocal
#pragma HLS INTERFACE mode=ap_none port=phong
#pragma HLS INTERFACE mode=axis port=requests
#pragma HLS INTERFACE mode=axis port=colours
#pragma HLS INTERFACE mode=ap_ctrl_none port=return
#pragma HLS PIPELINE II = 1
  // clang-format on
  static ShaderTables tables;
  const Formats& f = kDefaultFormats;
  if (table_we && !table_select) {
    std::uint16_t* entry = tables.rgba[table_address & ((1u << f.voxel_bits) - 1)];
    for (int c = 0; c < 4; ++c) entry[c] = static_cast<std::uint16_t>(table_data >> (16 * c));
  } else if (table_we) {
    std::uint16_t* entry = tables.reflectance[table_address & ((1u << f.normal_bits) - 1)];
    entry[0] = static_cast<std::uint16_t>(table_data);
    entry[1] = static_cast<std::uint16_t>(table_data >> 16);
  }
  ShaderRegisters regs;
  regs.light[0] = light_x, regs.light[1] = light_y, regs.light[2] = light_z;
  regs.anisotropy[0] = anisotropy_x, regs.anisotropy[1] = anisotropy_y;
  regs.anisotropy[2] = anisotropy_z;
  regs.fade_reciprocal = fade_reciprocal;
  regs.phong = phong;
  ShaderRequest r;
  if (requests.read_nb(r)) colours.write(shade_sample(r.sample, r.gradient, tables, regs, f));
}

void load_shader_tables(const ShaderTables& tables) {
  const Formats& f = kDefaultFormats;
  hls::stream<ShaderRequest> no_requests("no requests");
  hls::stream<Rgba16> no_colours("no colours");
  auto write = [&](bool select, int address, std::uint64_t data) {
    shader(true, select, static_cast<std::uint16_t>(address), data, 0, 0, 0, 0, 0, 0, 0, false,
           no_requests, no_colours);
  };
  for (int i = 0; i < (1 << f.voxel_bits); ++i) {
    std::uint64_t data = 0;
    for (int c = 0; c < 4; ++c) data |= std::uint64_t{tables.rgba[i][c]} << (16 * c);
    write(false, i, data);
  }
  for (int i = 0; i < (1 << f.normal_bits); ++i) {
    write(true, i, tables.reflectance[i][0] | (std::uint64_t{tables.reflectance[i][1]} << 16));
  }
}

void shade_through_top(const ShaderRegisters& regs, hls::stream<ShaderRequest>& requests,
                       hls::stream<Rgba16>& colours, int count) {
  for (int i = 0; i < count; ++i) {
    shader(false, false, 0, 0, regs.light[0], regs.light[1], regs.light[2], regs.anisotropy[0],
           regs.anisotropy[1], regs.anisotropy[2], regs.fade_reciprocal, regs.phong, requests,
           colours);
  }
}

}  // namespace erp::hw
