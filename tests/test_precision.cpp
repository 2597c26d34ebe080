// The narrowest-width search: what it reports as narrowest meets the budget and one bit less
// does not; the joint widths meet the budget together.
#include <gtest/gtest.h>

#include <cstdio>

#include "host/precision_search.h"

namespace erp {
namespace {

TEST(Precision, NarrowestWidthsAreTheEdgeOfTheBudget) {
  SceneRequest req;
  req.phantom = "checker:48";
  req.width = req.height = 96;
  const Scene scene = load_scene(req);
  ThreadPool pool(2);
  const host::Budget budget{45, 3};
  const host::PrecisionReport r =
      host::search_precision(scene, {}, budget, {"alpha_bits", "weight_bits", "accum_bits"}, pool,
                             [](const std::string&, int, int) {});
  EXPECT_TRUE(r.defaults.meets);
  ASSERT_EQ(r.narrowest_alone.size(), 3u);
  for (const auto& [name, bits] : r.narrowest_alone) {
    std::printf("%s: narrowest alone %d\n", name.c_str(), bits);
    ASSERT_GT(bits, 0) << name;
    bool found = false;
    for (const host::SweepPoint& p : r.sweep) {
      if (p.format != name) continue;
      if (p.bits == bits) {
        EXPECT_TRUE(p.result.meets);
        found = true;
      }
      if (p.bits == bits - 1) {
        EXPECT_FALSE(p.result.meets) << name;
      }
    }
    EXPECT_TRUE(found);
  }
  EXPECT_TRUE(r.joint.meets);
  EXPECT_GE(r.joint.psnr_db, budget.min_psnr_db);
  EXPECT_LE(r.joint.max_abs, budget.max_abs);
  std::printf("joint: alpha %d weight %d accum %d, PSNR %.2f dB, max %d/255\n",
              r.joint.formats.alpha_bits, r.joint.formats.weight_bits, r.joint.formats.accum_bits,
              r.joint.psnr_db, r.joint.max_abs);
  // Everything else stays at its default.
  EXPECT_EQ(r.joint.formats.voxel_bits, hw::kDefaultFormats.voxel_bits);
}

}  // namespace
}  // namespace erp
