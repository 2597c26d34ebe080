// The TDATA layouts of testbench/axis_words.h, which the Verilator benches and the
// co-simulation transactors share, against beats packed by hand from the bit layout written
// out here (as each hls/rtl/ module's header comment states it). A packing error the benches
// and transactors shared would pass them both; it cannot pass this.
#include <gtest/gtest.h>

#include "testbench/axis_words.h"

namespace erp::rtl {
namespace {

// The layouts below are written for the default widths.
TEST(AxisWords, DefaultWidthsTheseLayoutsAreWrittenFor) {
  ASSERT_EQ(hw::kDefaultFormats.accum_bits, 16);
  ASSERT_EQ(hw::kDefaultFormats.voxel_bits, 12);
}

// gradient_unit.sv neighbours_TDATA: before x, y, z, after x, y, z of 12 bits (x low), then
// the border bits of x, y, z at 72, 73, 74; gradients_TDATA: gx, gy, gz as 32-bit words.
TEST(AxisWords, GradientNeighbours) {
  hw::GradientNeighbours n;
  n.before[0] = 0xabc;  // bits 0-11
  n.before[2] = 0x001;  // bit 24
  n.after[1] = 0xfff;   // bits 48-59
  n.border[0] = true;   // bit 72
  n.border[2] = true;   // bit 74
  const Words w = pack_gradient_neighbours(n, 12);
  ASSERT_GE(w.size(), 3u);
  EXPECT_EQ(w[0], 0x01000abcu);
  EXPECT_EQ(w[1], 0x0fff0000u);  // bits 48-59: the high half of word 1
  EXPECT_EQ(w[2], 0x00000500u);  // bits 72 and 74: word 2 bits 8 and 10
  for (std::size_t i = 3; i < w.size(); ++i) EXPECT_EQ(w[i], 0u);
  const Words g = pack_voxel_gradient({{-2, 7, -16380}});
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0], 0xfffffffeu);
  EXPECT_EQ(g[1], 7u);
  EXPECT_EQ(g[2], 0xffffc004u);
}

// sample_gate.sv beats_TDATA: colour r, g, b, a, in front, own, 16 bits each, r low;
// colours_TDATA: r, g, b, a, then the keep bit at 64.
TEST(AxisWords, GateBeat) {
  const Words w = pack_gate_beat({{0x1111, 0x2222, 0x3333, 0x4444}, 0xfffe, 0x0102}, 16);
  ASSERT_GE(w.size(), 3u);
  EXPECT_EQ(w[0], 0x22221111u);
  EXPECT_EQ(w[1], 0x44443333u);
  EXPECT_EQ(w[2], 0x0102fffeu);  // own : in front
  const Words c = pack_gated_colour({{0x1111, 0x2222, 0x3333, 0x4444}, true}, 16);
  ASSERT_GE(c.size(), 3u);
  EXPECT_EQ(c[1], 0x44443333u);
  EXPECT_EQ(c[2], 1u);
  EXPECT_EQ(pack_gated_colour({{0, 0, 0, 0}, false}, 16)[2], 0u);
}

// compositor.sv beats_TDATA: sample r, g, b, a, then partial r, g, b, a; 16 bits each, r low.
TEST(AxisWords, CompositorBeat) {
  const hw::CompositorBeat beat{{0x1234, 0x5678, 0x9abc, 0xdef0}, {0x1111, 0x2222, 0x3333, 0x4444}};
  const Words w = pack_compositor_beat(beat, 16);
  ASSERT_GE(w.size(), 4u);
  EXPECT_EQ(w[0], 0x56781234u);  // bits 0-31: sample g:r
  EXPECT_EQ(w[1], 0xdef09abcu);  // bits 32-63: sample a:b
  EXPECT_EQ(w[2], 0x22221111u);  // bits 64-95: partial g:r
  EXPECT_EQ(w[3], 0x44443333u);  // bits 96-127: partial a:b
  for (std::size_t i = 4; i < w.size(); ++i) EXPECT_EQ(w[i], 0u);
}

// compositor.sv / resampler.sv rays_TDATA: r, g, b, a, 16 bits each.
TEST(AxisWords, RgbaRoundTrip) {
  const Words w = {0xbbbbaaaau, 0xddddccccu};
  const hw::Rgba16 c = unpack_rgba(w, 16);
  EXPECT_EQ(c.r, 0xaaaau);
  EXPECT_EQ(c.g, 0xbbbbu);
  EXPECT_EQ(c.b, 0xccccu);
  EXPECT_EQ(c.a, 0xddddu);
  const Words back = pack_rgba(c, 16);
  EXPECT_EQ(back[0], w[0]);
  EXPECT_EQ(back[1], w[1]);
}

// resampler.sv windows_TDATA: taps (-1,-1) .. (+1,+1) row by row, each r, g, b, a of 16 bits:
// tap t channel c at bit 16 * (4t + c).
TEST(AxisWords, MergeWindow) {
  hw::MergeWindow window;
  window.tap[4].a = 0xbeef;  // the centre's alpha: bit 16 * 19 = 304, word 9 high half
  window.tap[8].r = 0x0001;  // the last tap's red: bit 16 * 32 = 512, word 16
  window.tap[0].g = 0x8000;  // bit 16 * 1 + 15 = 31: the top bit of word 0
  const Words w = pack_merge_window(window, 16);
  ASSERT_GE(w.size(), 18u);
  for (std::size_t i = 0; i < w.size(); ++i) {
    const std::uint32_t want = i == 0 ? 0x80000000u : (i == 9 ? 0xbeef0000u : (i == 16 ? 1u : 0u));
    EXPECT_EQ(w[i], want) << "word " << i;
  }
}

// shader.sv requests_TDATA: the 16-bit sample, then gradient x, y, z as 32-bit two's
// complement, each split in a low and a high 16-bit half.
TEST(AxisWords, ShaderRequest) {
  hw::ShaderRequest q;
  q.sample = 0x0abc;
  q.gradient[0] = -2;          // 0xfffffffe
  q.gradient[1] = 0x00012345;  // halves 0x2345, 0x0001
  q.gradient[2] = 0x7fff0001;  // halves 0x0001, 0x7fff
  const Words w = pack_shader_request(q);
  ASSERT_GE(w.size(), 4u);
  EXPECT_EQ(w[0], 0xfffe0abcu);  // gx low : sample
  EXPECT_EQ(w[1], 0x2345ffffu);  // gy low : gx high
  EXPECT_EQ(w[2], 0x00010001u);  // gz low : gy high
  EXPECT_EQ(w[3], 0x00007fffu);  // gz high
}

// sampler.sv requests_TDATA: x position (two's complement) in bits 0-31, y in 32-63.
TEST(AxisWords, SamplerRequest) {
  const Words w = pack_sampler_request({-5, 0x00123456});
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0], 0xfffffffbu);
  EXPECT_EQ(w[1], 0x00123456u);
}

// ray_stepper.sv positions_TDATA: the weighted position in bits 0-31, in_volume at bit 32.
TEST(AxisWords, StepperPosition) {
  const hw::AxisPosition p = unpack_position({0x80000001u, 1u});
  EXPECT_EQ(p.weighted, static_cast<std::int32_t>(0x80000001u));
  EXPECT_TRUE(p.in_volume);
  EXPECT_FALSE(unpack_position({7u, 2u}).in_volume);  // only bit 32 is the flag
}

// shader.sv table port: an RGBA entry as {a, b, g, r} x 16 bits (r low), then the reflectance
// entries as {highlight, shade}.
TEST(AxisWords, ShaderTableWrites) {
  auto tables = std::make_unique<hw::ShaderTables>();
  tables->rgba[7][0] = 1, tables->rgba[7][1] = 2, tables->rgba[7][2] = 3, tables->rgba[7][3] = 4;
  tables->reflectance[5][0] = 0x0123, tables->reflectance[5][1] = 0x0456;
  const auto writes = shader_table_writes(*tables);
  const int entries = 1 << hw::kDefaultFormats.voxel_bits;
  ASSERT_EQ(writes.size(),
            static_cast<std::size_t>(entries + (1 << hw::kDefaultFormats.normal_bits)));
  EXPECT_FALSE(writes[7].reflectance);
  EXPECT_EQ(writes[7].address, 7);
  EXPECT_EQ(writes[7].data, 0x0004000300020001ull);
  EXPECT_TRUE(writes[entries + 5].reflectance);
  EXPECT_EQ(writes[entries + 5].address, 5);
  EXPECT_EQ(writes[entries + 5].data, 0x04560123ull);
}

}  // namespace
}  // namespace erp::rtl
