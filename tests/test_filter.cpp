// The Bartlett merge and bilinear split between regions (paper section 3.1, equation 6).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "reference/ray_buffer.h"
#include "reference/renderer.h"
#include "test_support.h"

namespace erp {
namespace {

RayBuffer impulse(const Region& r, int kx, int ky) {
  RayBuffer b(r.x, r.y);
  b.at_local(kx - r.x.lo, ky - r.y.lo) = {1, 1, 1, 1};
  return b;
}

double sum_alpha(const RayBuffer& b) {
  double s = 0;
  for (const Rgba& r : b.rays) s += r.a;
  return s;
}

// Merges region `from`'s buffer down to region 0.
RayBuffer merge_down(const RenderPlan& plan, RayBuffer b, int from) {
  for (int i = from; i > 0; --i) b = bartlett_merge(b, plan.regions[i], plan.regions[i - 1]);
  return b;
}

class FilterTest : public ::testing::TestWithParam<Vec3> {};

// Two cascaded merges equal one 9-tap Bartlett filter, weights [0,1,2,3,4,3,2,1,0]/16 per axis.
TEST_P(FilterTest, TwoMergesAreTheNineTapTentOfEquation6) {
  const RenderPlan plan = test::plan_for(64, GetParam());
  ASSERT_GE(plan.regions.size(), 3u);
  const Region &r0 = plan.regions[0], &r1 = plan.regions[1], &r2 = plan.regions[2];
  // A baseplane ray whose region-2 ancestors lie well inside region 2's window.
  auto ancestor = [](int j, int s1, int s2) { return 2 * (2 * j - s1) - s2; };
  auto pick = [&](const Lattice& l0, const Lattice& l2, int s1, int s2) {
    const int middle = (l2.lo + l2.hi) / 2;
    int best = l0.lo;
    for (int j = l0.lo; j <= l0.hi; ++j) {
      if (std::abs(ancestor(j, s1, s2) - middle) < std::abs(ancestor(best, s1, s2) - middle)) {
        best = j;
      }
    }
    return best;
  };
  const int sx1 = r1.continuation_shift_x, sx2 = r2.continuation_shift_x;
  const int sy1 = r1.continuation_shift_y, sy2 = r2.continuation_shift_y;
  const int jx = pick(r0.x, r2.x, sx1, sx2), jy = pick(r0.y, r2.y, sy1, sy2);
  const int cx = ancestor(jx, sx1, sx2), cy = ancestor(jy, sy1, sy2);
  ASSERT_GT(cx - 4, r2.x.lo);
  ASSERT_LT(cx + 4, r2.x.hi);
  ASSERT_GT(cy - 4, r2.y.lo);
  ASSERT_LT(cy + 4, r2.y.hi);
  const double tent[9] = {0, 1, 2, 3, 4, 3, 2, 1, 0};
  for (int dy = -4; dy <= 4; ++dy) {
    for (int dx = -4; dx <= 4; ++dx) {
      const RayBuffer out = merge_down(plan, impulse(r2, cx + dx, cy + dy), 2);
      const double w = out.at_local(jx - r0.x.lo, jy - r0.y.lo).a;
      EXPECT_DOUBLE_EQ(w, tent[dx + 4] * tent[dy + 4] / 256.0) << dx << "," << dy;
    }
  }
  std::printf("impulse response of two merges along x:");
  for (int dx = -4; dx <= 4; ++dx) {
    const RayBuffer out = merge_down(plan, impulse(r2, cx + dx, cy), 2);
    double row = 0;
    for (int j = r0.y.lo; j <= r0.y.hi; ++j) row += out.at_local(jx - r0.x.lo, j - r0.y.lo).a;
    std::printf(" %g/16", row * 16);
  }
  std::printf("\n");
}

// Every ray of region i (away from the window edges) reaches the baseplane with total weight
// 1/4^i, whether it is a kept (centre) ray or one between.
TEST_P(FilterTest, EveryRegionIRayWeighsOneQuarterToTheI) {
  const RenderPlan plan = test::plan_for(64, GetParam());
  for (int i = 1; i < static_cast<int>(plan.regions.size()); ++i) {
    const Region& r = plan.regions[i];
    for (int d = 0; d < 4; ++d) {
      const int kx = (r.x.lo + r.x.hi) / 2 + d, ky = (r.y.lo + r.y.hi) / 2 + (d & 1);
      const double total = sum_alpha(merge_down(plan, impulse(r, kx, ky), i));
      EXPECT_DOUBLE_EQ(total, std::ldexp(1.0, -2 * i)) << "region " << i << " ray " << kx;
    }
  }
}

// The exact area-weighted merge is the Bartlett filter: at a region boundary the lattice spacing
// doubles, so the region i-1 ray centred on region i's ray c covers the cell [c - 1, c + 1] of
// region i's rays (in their spacing), whose cells are [k - 1/2, k + 1/2]; weighting each by its
// overlap over the coarse cell's area gives 1/4, 1/2, 1/4 per axis. An area-weighted option
// would therefore be this same merge, so none is offered.
TEST_P(FilterTest, OneMergeIsTheExactAreaWeightedMerge) {
  const RenderPlan plan = test::plan_for(64, GetParam());
  for (std::size_t i = 1; i < plan.regions.size(); ++i) {
    const Region &back = plan.regions[i], &front = plan.regions[i - 1];
    // The front ray whose centre 2j - shift lies nearest the middle of back's window.
    auto central = [](const Lattice& f, const Lattice& b, int shift) {
      int best = f.lo;
      for (int j = f.lo; j <= f.hi; ++j) {
        if (std::abs(2 * j - shift - (b.lo + b.hi) / 2) <
            std::abs(2 * best - shift - (b.lo + b.hi) / 2)) {
          best = j;
        }
      }
      return best;
    };
    const int jx = central(front.x, back.x, back.continuation_shift_x);
    const int jy = central(front.y, back.y, back.continuation_shift_y);
    const int cx = 2 * jx - back.continuation_shift_x, cy = 2 * jy - back.continuation_shift_y;
    ASSERT_GT(cx - 2, back.x.lo);
    ASSERT_LT(cx + 2, back.x.hi);
    ASSERT_GT(cy - 2, back.y.lo);
    ASSERT_LT(cy + 2, back.y.hi);
    auto overlap = [](double a0, double a1, double b0, double b1) {
      return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
    };
    for (int dy = -2; dy <= 2; ++dy) {
      for (int dx = -2; dx <= 2; ++dx) {
        const double area = overlap(dx - 0.5, dx + 0.5, -1, 1) * overlap(dy - 0.5, dy + 0.5, -1, 1);
        const RayBuffer merged = bartlett_merge(impulse(back, cx + dx, cy + dy), back, front);
        EXPECT_DOUBLE_EQ(merged.at_local(jx - front.x.lo, jy - front.y.lo).a, area / 4.0)
            << "boundary " << i << " offset " << dx << "," << dy;
      }
    }
  }
}

// The split is the transpose of the merge (times 4 in 2D): <M a, b> = <a, S b> / 4.
TEST_P(FilterTest, SplitIsTheTransposeOfTheMerge) {
  const RenderPlan plan = test::plan_for(64, GetParam());
  std::mt19937 rng(1234);
  std::printf("seed 1234\n");
  std::uniform_real_distribution<float> u(0, 1);
  for (std::size_t i = 1; i < plan.regions.size(); ++i) {
    const Region &back = plan.regions[i], &front = plan.regions[i - 1];
    RayBuffer a(back.x, back.y), b(front.x, front.y);
    for (Rgba& r : a.rays) r.a = u(rng);
    for (Rgba& r : b.rays) r.a = u(rng);
    const RayBuffer ma = bartlett_merge(a, back, front);
    const RayBuffer sb = bilinear_split(b, back);
    double lhs = 0, rhs = 0;
    for (std::size_t k = 0; k < b.rays.size(); ++k) lhs += double(ma.rays[k].a) * b.rays[k].a;
    for (std::size_t k = 0; k < a.rays.size(); ++k) rhs += double(a.rays[k].a) * sb.rays[k].a;
    EXPECT_NEAR(lhs, rhs / 4, 1e-6 * std::fabs(lhs)) << "boundary " << i;
  }
}

std::string eye_name(const ::testing::TestParamInfo<Vec3>& info) {
  static const char* const kNames[] = {"IntegerEye", "FractionalEye", "EyeBeside"};
  return kNames[info.index];
}

INSTANTIATE_TEST_SUITE_P(Eyes, FilterTest,
                         ::testing::Values(Vec3{31, 31, -4}, Vec3{20.3, 40.7, -3.6},
                                           Vec3{-15, 30, -4.5}),
                         eye_name);

// The same fact through the whole renderer: a single bright slice in region i, seen through a
// faint transfer function (compositing aside), adds up on the baseplane to samples * eps / 4^i.
TEST(FilterRender, SampleWeightThroughTheRenderer) {
  const int n = 64;
  const Vec3 eye{31, 31, -4};
  const RenderPlan plan = test::plan_for(n, eye);
  const float eps = 1.0f / 1024;
  const TransferFunction tf(
      {{0.0, {0, 0, 0, 0}}, {0.5, {0, 0, 0, 0}}, {0.51, {1, 1, 1, eps}}, {1.0, {1, 1, 1, eps}}});
  RenderOptions opt;
  opt.shading = Shading::kNone;
  ThreadPool pool(2);
  for (int z0 : {2, 9, 25, 50}) {
    Volume volume;
    volume.dims = {n, n, n};
    volume.allocate(VoxelType::kUint8);
    for (std::size_t i = 0; i < static_cast<std::size_t>(n) * n; ++i) {
      volume.set_code(static_cast<std::size_t>(z0) * n * n + i, 255);
    }
    const RenderVolume v(volume, {0, 255}, plan.frame, pool);
    const RenderResult r =
        render_reference(v, plan, test::camera_at(eye, {31, 31, 31}), tf, opt, pool);
    const int region = plan.region_of_slice(z0);
    const double expected = plan.slice_rays(z0).samples() * double(eps) / std::pow(4.0, region);
    const double got = sum_alpha(r.baseplane);
    std::printf("slice %2d region %d: baseplane weight %.6f expected %.6f\n", z0, region, got,
                expected);
    EXPECT_NEAR(got, expected, 1e-4 * expected);
  }
}

}  // namespace
}  // namespace erp
