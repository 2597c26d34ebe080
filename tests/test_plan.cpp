// Render plan: regions, windows, lattices and per-slice sample counts (SPEC section 1, the
// paper's Figure 4 and equations 10, 11, 13, 14).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "reference/error.h"
#include "test_support.h"

namespace erp {
namespace {

using test::plan_for;

TEST(Plan, PaperFigure4SevenCubedEyeThreeInFront) {
  const RenderPlan plan = plan_for(7, {3, 3, -3});
  EXPECT_EQ(plan.frame.major_axis_name(), "+z");
  EXPECT_DOUBLE_EQ(plan.e, 3);
  ASSERT_EQ(plan.regions.size(), 2u);
  EXPECT_DOUBLE_EQ(plan.regions[0].z_front, 0);
  EXPECT_DOUBLE_EQ(plan.regions[0].z_rear, 3);
  EXPECT_DOUBLE_EQ(plan.regions[1].z_front, 3);
  EXPECT_DOUBLE_EQ(plan.regions[1].z_rear, 9);
  // Slice 3 sits on the boundary and belongs to the region behind it.
  EXPECT_EQ(plan.regions[0].slice_first, 0);
  EXPECT_EQ(plan.regions[0].slice_last, 2);
  EXPECT_EQ(plan.regions[1].slice_first, 3);
  EXPECT_EQ(plan.regions[1].slice_last, 6);
  // Between 7 and 14 samples per row on every slice; the rear lattice lies on voxel centres.
  for (int z = 0; z < 7; ++z) {
    const SliceRays s = plan.slice_rays(z);
    EXPECT_GE(s.columns(), 7) << "slice " << z;
    EXPECT_LE(s.columns(), 14) << "slice " << z;
    EXPECT_EQ(s.columns(), s.rows());
  }
  EXPECT_EQ(plan.slice_rays(6).columns(), 9);   // spacing 9/12
  EXPECT_EQ(plan.slice_rays(3).columns(), 13);  // spacing 1/2: every half voxel
  EXPECT_EQ(plan.slice_rays(2).columns(), 7);   // region 0, spacing 5/6
  EXPECT_EQ(plan.slice_rays(0).columns(), 13);
  EXPECT_DOUBLE_EQ(plan.regions[1].x.offset, 0);
  EXPECT_DOUBLE_EQ(plan.regions[0].x.offset, 0);
}

TEST(Plan, EverySliceSampledOnceAndRegionsDoubling) {
  for (double e : {0.4, 1.0, 2.5, 7.0, 31.0, 64.0, 500.0}) {
    const RenderPlan plan = plan_for(64, {31.5, 20, -e});
    for (std::size_t i = 0; i < plan.regions.size(); ++i) {
      const Region& r = plan.regions[i];
      EXPECT_NEAR(r.z_rear + e, 2 * (r.z_front + e), 1e-9);
      if (i > 0) {
        EXPECT_EQ(r.slice_first, plan.regions[i - 1].slice_last + 1);
      }
    }
    EXPECT_EQ(plan.regions.front().slice_first, 0);
    EXPECT_EQ(plan.regions.back().slice_last, 63);
    EXPECT_GE(plan.regions.back().z_rear, 63);
    // As many regions as it takes and no more.
    if (plan.regions.size() > 1) {
      EXPECT_LT(plan.regions[plan.regions.size() - 2].z_rear, 63);
    }
    EXPECT_LE(plan.regions.size(), static_cast<std::size_t>(std::log2(63 / e + 1)) + 2);
  }
}

// A merged ray is the exact continuation of its centre ray: ray j of region i-1 at that region's
// rear plane is where ray 2j - shift of region i reaches its front plane.
TEST(Plan, LatticesContinueExactlyAcrossBoundaries) {
  for (Vec3 eye : {Vec3{31, 31, -5}, Vec3{10.37, 40.81, -3.3}, Vec3{-20.2, 70.6, -9.9}}) {
    const RenderPlan plan = plan_for(64, eye);
    for (std::size_t i = 1; i < plan.regions.size(); ++i) {
      const Region& back = plan.regions[i];
      const Region& front = plan.regions[i - 1];
      for (int j = front.x.lo; j <= front.x.hi; j += 7) {
        const double at_front_rear = RenderPlan::ray_position(plan.eye.x, front.x.offset, j, 1.0);
        const double back_at_its_front = RenderPlan::ray_position(
            plan.eye.x, back.x.offset, 2 * j - back.continuation_shift_x, 0.5);
        EXPECT_NEAR(at_front_rear, back_at_its_front, 1e-9);
      }
      EXPECT_GE(front.x.offset, 0);
      EXPECT_LT(front.x.offset, 0.5);
    }
    // Integer eye: every region's rear lattice sits on voxel centres.
    if (eye.x == std::floor(eye.x)) {
      for (const Region& r : plan.regions) {
        EXPECT_EQ(r.x.offset, 0);
      }
    }
  }
}

TEST(Plan, WindowIsAboutTwoNOverTheVolumeAndWiderOffToTheSide) {
  const RenderPlan over = plan_for(64, {32, 32, -16});
  for (const Region& r : over.regions) {
    EXPECT_GE(r.x.count(), 2 * 64 - 2);
    EXPECT_LE(r.x.count(), 2 * 64 + 4);
  }
  EXPECT_NEAR(over.baseplane.dx, 0.5, 1e-12);
  EXPECT_EQ(over.baseplane.nx, over.regions[0].x.count());
  // Eye beside the volume, looking along +z: rays also enter through the x = 0 face.
  const RenderPlan side = make_plan({64, 64, 64}, {1, 1, 1},
                                    test::camera_at({-30, 32, -40}, {-30, 32, 0}), Method::kEr);
  EXPECT_EQ(side.frame.major_axis_name(), "+z");
  EXPECT_GT(side.regions[0].x.count(), 2 * 64 + 16);
}

// ER (SPEC section 1, paper equations 13 and 14): between Nx*Ny and 4*Nx*Ny in-volume samples per
// slice with the eye over the volume at voxel coordinates, for any eye distance.
TEST(Plan, ErSamplesPerSliceBetweenN2And4N2) {
  const int n = 48;
  for (double e : {1.0, 2.0, 5.0, 13.0, 47.0, 100.0, 1000.0}) {
    for (Vec3 xy : {Vec3{24, 24, 0}, Vec3{0, 47, 0}, Vec3{10, 30, 0}}) {
      const RenderPlan plan = plan_for(n, {xy.x, xy.y, -e});
      long long lo = 1ll << 60, hi = 0;
      for (int z = 0; z < n; ++z) {
        const long long s = plan.slice_rays(z).samples();
        lo = std::min(lo, s), hi = std::max(hi, s);
        EXPECT_GE(s, n * n) << "e " << e << " z " << z;
        EXPECT_LE(s, 4 * n * n) << "e " << e << " z " << z;
      }
      std::printf("e %7.1f eye (%2.0f,%2.0f): samples/slice in [%lld, %lld], N^2 = %d\n", e, xy.x,
                  xy.y, lo, hi, n * n);
    }
  }
  // Off-centre, fractional or beside the volume: the same up to one row and column of rounding.
  for (Vec3 eye : {Vec3{3.3, 17.8, -2.2}, Vec3{-30, 20, -10}, Vec3{90.5, -40.25, -33}}) {
    const RenderPlan plan = plan_for(n, eye);
    for (int z = 0; z < n; ++z) {
      const long long s = plan.slice_rays(z).samples();
      EXPECT_GE(s, (n - 1) * (n - 1)) << "z " << z;
      EXPECT_LE(s, 4 * n * n) << "z " << z;
    }
  }
}

// Undersampling and oversampling (paper equations 11 and 10): per axis, slice z has
// (N-1)/spacing + 1 rays in the volume, spacing (e+z)/e or (e+z)/(e+N-1), up to edge rounding.
TEST(Plan, UnderAndOverSamplesFollowEquations10And11) {
  const int n = 40;
  for (double e : {2.0, 8.0, 20.0, 80.0}) {
    const RenderPlan under = plan_for(n, {20, 20, -e}, Method::kUnder);
    const RenderPlan over = plan_for(n, {20, 20, -e}, Method::kOver);
    double under_total = 0, over_total = 0, eq11 = 0, eq10 = 0;
    for (int z = 0; z < n; ++z) {
      const double per_axis_under = (n - 1) * e / (e + z) + 1;
      const double per_axis_over = (n - 1) * (e + n - 1) / (e + z) + 1;
      const SliceRays u = under.slice_rays(z), o = over.slice_rays(z);
      EXPECT_NEAR(u.columns(), per_axis_under, 2.0) << "under e " << e << " z " << z;
      EXPECT_NEAR(u.rows(), per_axis_under, 2.0);
      EXPECT_NEAR(o.columns(), per_axis_over, 2.0) << "over e " << e << " z " << z;
      EXPECT_NEAR(o.rows(), per_axis_over, 2.0);
      under_total += u.samples(), over_total += o.samples();
      eq11 += per_axis_under * per_axis_under, eq10 += per_axis_over * per_axis_over;
    }
    std::printf("e %5.1f under %.0f (eq.11 %.0f)  over %.0f (eq.10 %.0f)\n", e, under_total, eq11,
                over_total, eq10);
    EXPECT_NEAR(under_total / eq11, 1.0, 0.1);
    EXPECT_NEAR(over_total / eq10, 1.0, 0.1);
    // The rear slice of oversampling and the front of undersampling have one ray per voxel.
    EXPECT_EQ(over.slice_rays(n - 1).samples(), n * n);
    EXPECT_EQ(under.slice_rays(0).samples(), n * n);
  }
}

TEST(Plan, OversamplingWorkGrowsWithoutBoundAsTheEyeApproaches) {
  long long previous = 0;
  for (double e : {64.0, 16.0, 4.0, 1.0}) {
    const RenderPlan over = plan_for(32, {16, 16, -e}, Method::kOver);
    const long long front = over.slice_rays(0).samples();
    EXPECT_GT(front, 2 * previous);
    previous = front;
  }
}

TEST(Plan, MajorAxisAndFlipForAllSixSides) {
  const int n = 32;
  struct Case {
    Vec3 eye;
    const char* axis;
  };
  for (const Case& c :
       {Case{{16, 16, -20}, "+z"}, Case{{16, 16, 60}, "-z"}, Case{{-20, 16, 16}, "+x"},
        Case{{60, 16, 16}, "-x"}, Case{{16, -20, 16}, "+y"}, Case{{16, 60, 16}, "-y"}}) {
    const RenderPlan plan = plan_for(n, c.eye);
    EXPECT_EQ(plan.frame.major_axis_name(), c.axis);
    EXPECT_DOUBLE_EQ(plan.e, 20 + (c.eye.x == 60 || c.eye.y == 60 || c.eye.z == 60 ? 9 : 0));
  }
  // Outside two slabs: the axis most parallel to the view wins.
  const Camera cam = test::camera_at({-50, 16, -5}, {16, 16, 10});
  EXPECT_EQ(make_plan({n, n, n}, {1, 1, 1}, cam, Method::kEr).frame.major_axis_name(), "+x");
}

TEST(Plan, EyeInsideTheVolumeIsAnError) {
  EXPECT_THROW(plan_for(32, {16, 16, 16}), InputError);
  EXPECT_THROW(plan_for(32, {0, 0, 0}), InputError);
  EXPECT_NO_THROW(plan_for(32, {16, 16, -0.5}));
}

TEST(Plan, AnisotropicSpacingWorksInIndexSpace) {
  // Physical eye 10 mm in front of a volume with 2 mm slices is 5 slices in front.
  const Camera cam = test::camera_at({31, 31, -10}, {31, 31, 60});
  const RenderPlan plan = make_plan({64, 64, 64}, {1, 1, 2}, cam, Method::kEr);
  EXPECT_DOUBLE_EQ(plan.e, 5);
  EXPECT_DOUBLE_EQ(plan.spacing[2], 2);
}

TEST(Plan, OversamplingWindowLimitIsAnError) {
  EXPECT_THROW(plan_for(512, {256, 256, -0.01}, Method::kOver), InputError);
}

}  // namespace
}  // namespace erp
