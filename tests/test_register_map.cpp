// The control-register image: what the driver writes decodes to exactly the registers the host
// quantised, tables included, and a damaged image is refused.
#include <gtest/gtest.h>

#include <cstring>

#include "host/registers.h"
#include "test_support.h"
#include "tlm/register_map.h"

namespace erp {
namespace {

TEST(RegisterMap, StripImageRoundTrip) {
  const Camera cam = test::camera_at({10.3, 80.7, -7.1}, {31, 31, 31});
  const RenderPlan plan = make_plan({64, 50, 70}, {1, 1.5, 0.8}, cam, Method::kEr);
  tlm_model::SectionImage strip;
  strip.regs = host::make_registers(plan, cam, {}, hw::kDefaultFormats);
  strip.baseplane = 0x123456789abcull;  // past 4 GiB: both address words carry bits
  strip.rows_from = 3, strip.rows_to = 17, strip.rows = 21, strip.window_rows = 90;
  const tlm_model::SectionImage back = tlm_model::decode_section(tlm_model::encode_section(strip));
  EXPECT_EQ(back.baseplane, strip.baseplane);
  EXPECT_EQ(back.rows_from, 3);
  EXPECT_EQ(back.rows_to, 17);
  EXPECT_EQ(back.rows, 21);
  EXPECT_EQ(back.window_rows, 90);
  ASSERT_EQ(back.regs.regions.size(), strip.regs.regions.size());
  EXPECT_EQ(back.regs.regions.back().step_y.first_position,
            strip.regs.regions.back().step_y.first_position);
  EXPECT_THROW(tlm_model::decode_section({1, 2, 3}), std::runtime_error);
}

TEST(RegisterMap, FrameRegistersRoundTrip) {
  for (Order o : {Order::kBackToFront, Order::kFrontToBack}) {
    const Camera cam = test::camera_at({10.3, 80.7, -7.1}, {31, 31, 31});
    const RenderPlan plan = make_plan({64, 50, 70}, {1, 1.5, 0.8}, cam, Method::kEr);
    RenderOptions opt;
    opt.order = o;
    const hw::FrameRegisters regs = host::make_registers(plan, cam, opt, hw::kDefaultFormats);
    const hw::FrameRegisters back = tlm_model::decode_frame(tlm_model::encode_frame(regs));
    EXPECT_EQ(std::memcmp(&back.formats, &regs.formats, sizeof regs.formats), 0);
    EXPECT_EQ(back.front_to_back, regs.front_to_back);
    EXPECT_EQ(back.termination_opacity, regs.termination_opacity);
    EXPECT_EQ(back.shader.fade_reciprocal, regs.shader.fade_reciprocal);
    ASSERT_EQ(back.regions.size(), regs.regions.size());
    for (std::size_t i = 0; i < regs.regions.size(); ++i) {
      const hw::RegionRegisters &a = regs.regions[i], &b = back.regions[i];
      EXPECT_EQ(a.slice_first, b.slice_first);
      EXPECT_EQ(a.x.first, b.x.first);
      EXPECT_EQ(a.y.count, b.y.count);
      EXPECT_EQ(a.shift_x, b.shift_x);
      EXPECT_EQ(a.step_x.first_position, b.step_x.first_position);
      EXPECT_EQ(a.step_y.spacing_step, b.step_y.spacing_step);
      EXPECT_EQ(a.step_y.position_step, b.step_y.position_step);
    }
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(back.dims[a], regs.dims[a]);
      EXPECT_EQ(back.shader.light[a], regs.shader.light[a]);
      EXPECT_EQ(back.shader.anisotropy[a], regs.shader.anisotropy[a]);
    }
  }
}

TEST(RegisterMap, TablesRoundTripAndDamageIsRefused) {
  const hw::Formats& f = hw::kDefaultFormats;
  const auto tables = host::make_tables(TransferFunction::from_spec("mri"), {}, f);
  auto back = std::make_unique<hw::ShaderTables>();
  const auto words = tlm_model::encode_tables(*tables, f);
  tlm_model::decode_tables(words, f, *back);
  EXPECT_EQ(std::memcmp(back->rgba, tables->rgba, sizeof(tables->rgba[0]) << f.voxel_bits), 0);
  EXPECT_EQ(std::memcmp(back->reflectance, tables->reflectance,
                        sizeof(tables->reflectance[0]) << f.normal_bits),
            0);
  EXPECT_THROW(tlm_model::decode_tables({words.begin(), words.begin() + 10}, f, *back),
               std::runtime_error);
  auto frame = tlm_model::encode_frame(host::make_registers(
      test::plan_for(16, {8, 8, -3}), test::camera_at({8, 8, -3}, {7.5, 7.5, 7.5}), {}, f));
  frame[0] ^= 1;
  EXPECT_THROW(tlm_model::decode_frame(frame), std::runtime_error);
  frame[0] ^= 1;
  frame.resize(frame.size() - 3);
  EXPECT_THROW(tlm_model::decode_frame(frame), std::runtime_error);
}

}  // namespace
}  // namespace erp
