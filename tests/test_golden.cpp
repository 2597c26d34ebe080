// The fixed-point golden model against the float reference: whole frames within the error
// budget, determinism, and the plan and filter facts the float model satisfies.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <random>

#include "hls/golden/merge_rows.h"
#include "hls/golden/ray_row_sampler.h"
#include "hls/golden/ray_row_shader.h"
#include "host/golden_frame.h"
#include "host/registers.h"
#include "reference/frame.h"
#include "test_support.h"

namespace erp {
namespace {

Scene scene_of(const std::string& phantom_or_file, int size) {
  SceneRequest req;
  if (phantom_or_file.find('/') == std::string::npos) {
    req.phantom = phantom_or_file;
  } else {
    req.volume_path = phantom_or_file;
  }
  req.width = req.height = size;
  return load_scene(req);
}

struct Pair {
  Frame reference;
  host::GoldenFrame golden;
  ImageDifference image;          // the warped 8-bit images
  BaseplaneDifference baseplane;  // before the shared warp
};

Pair both(const Scene& s, const RenderOptions& opt = {}, int threads = 2) {
  ThreadPool pool(threads);
  Pair p{render_frame(s, opt, pool),
         host::render_golden_frame(s, opt, hw::kDefaultFormats, pool),
         {},
         {}};
  p.image = compare_rgb8(p.golden.frame.image, p.reference.image);
  p.baseplane = compare_baseplanes(p.golden.frame.result.baseplane, p.reference.result.baseplane);
  return p;
}

// What this build measured, less a margin, so drift shows long before the error budget (the
// contract: 45 dB and 3/255 on the image) is at risk. Margins: 1 dB on each PSNR; the largest
// image error as measured; the largest baseplane error 0.5 levels above the measurement.
struct Regression {
  double image_db, covered_db, baseplane_db, baseplane_max;
  int image_max;
};

void expect_within_budget(const Pair& p, const std::string& what, const Regression& floor) {
  std::printf(
      "%-34s fixed vs float: image %6.2f dB (covered %6.2f dB, %lld px), max %d/255 | "
      "baseplane %6.2f dB, max %.3f levels (%lld rays) | samples %lld\n",
      what.c_str(), p.image.psnr_db, p.image.covered_psnr_db, p.image.covered_pixels,
      p.image.max_abs, p.baseplane.psnr_db, p.baseplane.max_abs, p.baseplane.covered_rays,
      p.golden.frame.result.samples);
  EXPECT_GE(p.image.psnr_db, 45.0) << what << ": the error budget";
  EXPECT_LE(p.image.max_abs, 3) << what << ": the error budget";
  EXPECT_GT(p.image.covered_pixels, 0) << what;
  EXPECT_GE(p.image.psnr_db, floor.image_db - 1.0) << what;
  EXPECT_GE(p.image.covered_psnr_db, floor.covered_db - 1.0) << what;
  EXPECT_LE(p.image.max_abs, floor.image_max) << what;
  EXPECT_GE(p.baseplane.psnr_db, floor.baseplane_db - 1.0) << what;
  EXPECT_LE(p.baseplane.max_abs, floor.baseplane_max + 0.5) << what;
}

TEST(Golden, CheckerPaperViewsWithinBudget) {
  Scene s = scene_of("checker", 512);
  expect_within_budget(both(s), "checker:256 eye -64, 127 deg", {66.0, 62.7, 70.9, 1.02, 1});
  s.view.eye = {128, 128, -128};
  s.view.fov_deg = 90;
  expect_within_budget(both(s), "checker:256 eye -128, 90 deg", {65.1, 62.5, 70.7, 0.97, 1});
}

TEST(Golden, Colin27MriWithinBudget) {
  const std::string ch2 = "/usr/share/mricron/templates/ch2.nii.gz";
  ASSERT_TRUE(std::filesystem::exists(ch2)) << "install Debian's mricron-data";
  Scene s = scene_of(ch2, 512);
  expect_within_budget(both(s), "ch2 anterior (default) view", {69.2, 63.1, 73.8, 0.47, 1});
  s.view.eye = {-150, 108, 90};  // from the side, close: several regions
  s.view.look_at = {90, 108, 90};
  s.view.up = {0, 0, -1};
  s.view.fov_deg = 70;
  expect_within_budget(both(s), "ch2 from the -x side", {66.1, 62.1, 72.1, 0.6, 1});
}

TEST(Golden, EveryMethodOrderAndShadingWithinBudget) {
  const Scene s = scene_of("checker:96", 256);
  // Measured, in the loop's order: method, then order, then Phong before none.
  const Regression measured[12] = {
      {66.4, 63.0, 70.5, 0.79, 1}, {61.1, 57.8, 72.4, 0.58, 1}, {66.1, 62.7, 69.8, 0.79, 1},
      {60.7, 57.4, 70.0, 0.57, 1}, {65.5, 62.4, 69.6, 0.79, 1}, {61.0, 57.9, 72.1, 0.54, 1},
      {65.1, 62.0, 68.9, 0.79, 1}, {60.5, 57.5, 69.8, 0.47, 1}, {65.8, 62.5, 69.5, 0.86, 1},
      {60.8, 57.5, 69.7, 0.69, 1}, {65.8, 62.5, 68.9, 2.31, 1}, {60.4, 57.1, 68.2, 2.52, 1}};
  int n = 0;
  for (Method m : {Method::kEr, Method::kUnder, Method::kOver}) {
    for (Order o : {Order::kBackToFront, Order::kFrontToBack}) {
      for (Shading sh : {Shading::kPhong, Shading::kNone}) {
        RenderOptions opt;
        opt.method = m, opt.order = o, opt.shading = sh;
        expect_within_budget(
            both(s, opt),
            method_name(m) + " " + order_name(o) + (sh == Shading::kPhong ? " phong" : " none"),
            measured[n++]);
      }
    }
  }
}

// Front to back with the eye beyond two faces: the region behind has a window that ends sooner
// than the one in front, so the opacity in front must be split from the whole old window (the
// golden engine once cut its last rows off, and pixels turned from 216/255 to black).
TEST(Golden, FrontToBackEyesBeyondTwoFacesWithinBudget) {
  Scene s = scene_of("checker:32", 128);
  RenderOptions opt;
  opt.order = Order::kFrontToBack;
  const Vec3 eyes[3] = {{-25, 15.5, 45}, {40.6, 15.5, 40.6}, {50, 15.5, 45}};
  const Regression measured[3] = {
      {63.1, 60.7, 68.4, 0.44, 1}, {61.1, 59.7, 68.9, 0.9, 1}, {61.5, 58.5, 69.3, 1.27, 1}};
  for (int i = 0; i < 3; ++i) {
    s.view.eye = eyes[i];
    s.view.look_at = {15.5, 15.5, 15.5};
    s.view.up = {0, -1, 0};
    s.view.fov_deg = 60;
    expect_within_budget(
        both(s, opt), "checker:32 f2b eye " + std::to_string(i) + " beyond two faces", measured[i]);
  }
}

TEST(Golden, EyesVeryNearAndVeryFarWithinBudget) {
  Scene s = scene_of("grid:64", 256);
  const double distances[4] = {0.25, 1.0, 3.5, 1000.0};
  const Regression measured[4] = {{68.9, 68.9, 64.9, 0.81, 1},
                                  {67.9, 67.1, 71.7, 0.36, 1},
                                  {68.2, 66.3, 67.1, 0.81, 1},
                                  {62.6, 61.2, 68.5, 0.77, 1}};
  for (int i = 0; i < 4; ++i) {
    const double e = distances[i];
    s.view.eye = {31.3, 30.6, -e};
    s.view.look_at = {31.5, 31.5, 31.5};
    s.view.fov_deg = e > 100 ? 4 : 120;
    expect_within_budget(both(s), "grid:64 eye distance " + std::to_string(e), measured[i]);
  }
}

TEST(Golden, SameBytesForAnyThreadCountAndRun) {
  const Scene s = scene_of("checker:64:3", 128);
  for (Order o : {Order::kBackToFront, Order::kFrontToBack}) {
    RenderOptions opt;
    opt.order = o;
    ThreadPool one(1);
    const auto first = host::render_golden_frame(s, opt, hw::kDefaultFormats, one);
    for (int threads : {1, 2, 3}) {
      ThreadPool pool(threads);
      const auto again = host::render_golden_frame(s, opt, hw::kDefaultFormats, pool);
      EXPECT_EQ(again.baseplane_hash(), first.baseplane_hash()) << threads;
      EXPECT_EQ(again.image_hash(), first.image_hash()) << threads;
      EXPECT_TRUE(again.baseplane_words.size() == first.baseplane_words.size());
    }
    std::printf("%s baseplane hash %016llx\n", order_name(o).c_str(),
                static_cast<unsigned long long>(first.baseplane_hash()));
  }
}

// Per-slice counts (SPEC section 1): the fixed positions give the same in-volume rays as the
// float plan, so the bounds of equations 13 and 14 hold for the golden model too.
TEST(Golden, PerSliceCountsMatchTheFloatPlan) {
  const int n = 48;
  for (double e : {1.0, 5.0, 13.0, 47.0, 200.0}) {
    for (Method m : {Method::kEr, Method::kUnder, Method::kOver}) {
      Scene s = scene_of("checker:48", 64);
      s.view.eye = {24, 20, -e};
      s.view.look_at = {24, 20, 24};
      ThreadPool pool(2);
      RenderOptions opt;
      opt.method = m;
      const auto g = host::render_golden_frame(s, opt, hw::kDefaultFormats, pool);
      const RenderPlan& plan = g.frame.result.plan;
      for (const SliceStat& st : g.frame.result.slices) {
        const SliceRays r = plan.slice_rays(st.z);
        EXPECT_EQ(st.columns, r.columns()) << method_name(m) << " e " << e << " z " << st.z;
        EXPECT_EQ(st.rows, r.rows()) << method_name(m) << " e " << e << " z " << st.z;
        EXPECT_EQ(st.samples, st.columns * st.rows);
        if (m == Method::kEr) {
          EXPECT_GE(st.samples, n * n);
          EXPECT_LE(st.samples, 4 * n * n);
        }
      }
    }
  }
}

// Equation 6 and section 3.1 in fixed point: an impulse of 255*256 (so no rounding is needed)
// through two merges gives 255 * [1,2,3,4,3,2,1] x [...] exactly, and a region-i impulse of
// 15*16^i reaches the baseplane with total weight 1/4^i, exactly.
TEST(Golden, FixedMergesKeepTheBartlettWeights) {
  const RenderPlan plan = test::plan_for(64, {31, 31, -4});
  const hw::FrameRegisters regs = host::make_registers(
      plan, test::camera_at({31, 31, -4}, {31, 31, 31}), {}, hw::kDefaultFormats);
  auto merge_down = [&](std::vector<hw::Rgba16> buf, int from) {
    for (int i = from; i > 0; --i) {
      const hw::RegionRegisters &back = regs.regions[i], &front = regs.regions[i - 1];
      std::vector<hw::Rgba16> out(static_cast<std::size_t>(front.x.count) * front.y.count);
      hw::bartlett_merge(buf.data(), back.x, back.y, back.shift_x, back.shift_y, out.data(),
                         front.x, front.y, hw::kDefaultFormats);
      buf = std::move(out);
    }
    return buf;
  };
  const hw::RegionRegisters &r0 = regs.regions[0], &r1 = regs.regions[1], &r2 = regs.regions[2];
  const int jx = 31, jy = 31;  // the ray under the eye
  const int cx = 2 * (2 * jx - r1.shift_x) - r2.shift_x,
            cy = 2 * (2 * jy - r1.shift_y) - r2.shift_y;
  const int tent[9] = {0, 1, 2, 3, 4, 3, 2, 1, 0};
  for (int dy = -4; dy <= 4; ++dy) {
    for (int dx = -4; dx <= 4; ++dx) {
      std::vector<hw::Rgba16> impulse(static_cast<std::size_t>(r2.x.count) * r2.y.count);
      impulse[static_cast<std::size_t>(cy + dy - r2.y.first) * r2.x.count + (cx + dx - r2.x.first)]
          .a = 255 * 256;
      const auto out = merge_down(impulse, 2);
      const auto got =
          out[static_cast<std::size_t>(jy - r0.y.first) * r0.x.count + (jx - r0.x.first)].a;
      EXPECT_EQ(got, static_cast<std::uint32_t>(255 * tent[dx + 4] * tent[dy + 4]))
          << dx << "," << dy;
    }
  }
  for (int i = 1; i <= 3; ++i) {
    const hw::RegionRegisters& r = regs.regions[i];
    std::vector<hw::Rgba16> impulse(static_cast<std::size_t>(r.x.count) * r.y.count);
    const std::uint32_t value = 15u << (4 * i);
    impulse[static_cast<std::size_t>(r.y.count / 2) * r.x.count + r.x.count / 2 + 1].a = value;
    long long total = 0;
    for (const hw::Rgba16& v : merge_down(impulse, i)) total += v.a;
    EXPECT_EQ(total * (1ll << (2 * i)), value) << "region " << i;
  }
}

// The stepper over the longest region of real plans: every stepped position within half a
// weight step of the exact ray position, for both processing orders.
TEST(Golden, StepperDriftOverTheLongestRegion) {
  struct Case {
    const char* name;
    std::array<int, 3> dims;
    Vec3 eye, look;
  };
  const Case cases[] = {
      {"checker:256 paper view", {256, 256, 256}, {128, 128, -64}, {128, 128, 128}},
      {"Colin27-sized, from -z", {181, 217, 181}, {90, 108, -180}, {90, 108, 90}},
      {"near fractional eye", {256, 256, 256}, {100.37, 140.81, -1.7}, {128, 128, 128}}};
  const hw::Formats& f = hw::kDefaultFormats;
  for (const Case& c : cases) {
    const Camera cam = test::camera_at(c.eye, c.look);
    const RenderPlan plan = make_plan(c.dims, {1, 1, 1}, cam, Method::kEr);
    std::size_t longest = 0;
    for (std::size_t i = 0; i < plan.regions.size(); ++i) {
      const Region& r = plan.regions[i];
      if (r.slice_last - r.slice_first >
          plan.regions[longest].slice_last - plan.regions[longest].slice_first) {
        longest = i;
      }
    }
    double worst = 0;
    for (Order o : {Order::kBackToFront, Order::kFrontToBack}) {
      RenderOptions opt;
      opt.order = o;
      const hw::FrameRegisters regs = host::make_registers(plan, cam, opt, f);
      const hw::RegionRegisters& rr = regs.regions[longest];
      const Region& r = plan.regions[longest];
      hw::AxisStepper sx(rr.step_x);
      const int count = r.slice_last - r.slice_first + 1;
      for (int n = 0; n < count; ++n) {
        const int z = o == Order::kFrontToBack ? r.slice_first + n : r.slice_last - n;
        if (n > 0) sx.next_slice(rr.step_x);
        std::int64_t position = sx.first_position;
        for (int k = 0; k < rr.x.count; ++k, position += sx.spacing) {
          const double exact =
              RenderPlan::ray_position(plan.eye.x, r.x.offset, r.x.lo + k, (z + plan.e) / r.depth);
          worst = std::max(worst,
                           std::fabs(std::ldexp(double(position), -f.position_frac_bits) - exact));
        }
      }
    }
    std::printf("%-24s longest region %zu (%d slices, %d rays): worst drift %.3g voxel\n", c.name,
                longest, plan.regions[longest].slice_last - plan.regions[longest].slice_first + 1,
                plan.regions[longest].x.count(), worst);
    EXPECT_LT(worst, std::ldexp(0.5, -f.weight_bits)) << c.name;
  }
}

// The shader's square root and priority encoder: the C-simulation forms equal the bounded
// loops synthesis builds, around every perfect square and on every bit.
TEST(FixedHelpers, FastSquareRootAndHighestBitEqualTheBoundedLoops) {
  for (std::uint64_t x = 0; x < (1u << 18); ++x) ASSERT_EQ(hw::isqrt(x), hw::isqrt_steps(x)) << x;
  std::mt19937_64 random(7);
  for (int i = 0; i < 200000; ++i) {
    // k^2 - 1, k^2 and k^2 + 1 for k up to 2^32 - 1, where the double root rounds up or down.
    const std::uint64_t k = (random() >> (random() % 33)) & 0xFFFFFFFFull;
    for (std::uint64_t x : {k * k - 1, k * k, k * k + 1, random(), random() >> 2}) {
      ASSERT_EQ(hw::isqrt(x), hw::isqrt_steps(x)) << x;
      ASSERT_EQ(hw::highest_bit(x), hw::highest_bit_steps(x)) << x;
    }
  }
  for (int b = 0; b < 64; ++b) {
    const std::uint64_t bit = std::uint64_t{1} << b;
    ASSERT_EQ(hw::highest_bit(bit), b);
    ASSERT_EQ(hw::highest_bit(bit | (bit - 1)), hw::highest_bit_steps(bit | (bit - 1)));
  }
  EXPECT_EQ(hw::highest_bit(0), hw::highest_bit_steps(0));
  EXPECT_EQ(hw::isqrt(~std::uint64_t{0}), hw::isqrt_steps(~std::uint64_t{0}));
}

// The vector-wide row sampling of the C simulation equals the sampler's scalar bilinear, sample
// for sample, and lists the same visible rays, at every weight width, for 16-bit voxels at full
// scale, edge taps (weight = one), row lengths off the vector width and a sparse alpha table.
// Both ways of reading the rows (gathers for scattered taps; loads and permutes for taps that
// rise by at most a voxel, as a region's rays do) and both alpha tests (the table, or its opaque
// runs) against the scalar kernel, at every weight width.
TEST(FixedHelpers, VectorRowSamplingEqualsTheScalarKernel) {
  std::mt19937 random(11);
  auto scattered = std::make_unique<hw::ShaderTables>();
  for (auto& entry : scattered->rgba) entry[3] = random() % 3 == 0 ? 0 : random() & 0xFFFF;
  // Three opaque runs, one at each end of the table.
  auto ranged = std::make_unique<hw::ShaderTables>();
  for (int i = 0; i < hw::kMaxTableEntries; ++i) {
    const bool opaque = i <= 3000 || (i >= 20000 && i < 20001) || i >= 60000;
    ranged->rgba[i][3] = opaque ? static_cast<std::uint16_t>(1 + random() % 0xFFFF) : 0;
  }
  const hw::AlphaRuns table_only = hw::alpha_runs(scattered->rgba, hw::kMaxTableEntries);
  const hw::AlphaRuns runs = hw::alpha_runs(ranged->rgba, hw::kMaxTableEntries);
  ASSERT_EQ(table_only.count, -1);
  ASSERT_EQ(runs.count, 3);
  EXPECT_EQ(runs.lo[1], 20000);
  EXPECT_EQ(runs.hi[1], 20000);
  EXPECT_EQ(runs.hi[2], hw::kMaxTableEntries - 1);
  const int nx = 97;
  std::vector<std::uint16_t> rows(2 * nx);
  for (int weight_bits = 2; weight_bits <= 16; ++weight_bits) {
    hw::Formats f = hw::kDefaultFormats;
    f.weight_bits = weight_bits;
    const std::int32_t one = 1 << weight_bits;
    for (int trial = 0; trial < 80; ++trial) {
      const bool dense = trial % 2 == 1, with_runs = trial % 4 >= 2;
      const hw::ShaderTables& tables = with_runs ? *ranged : *scattered;
      for (auto& v : rows) v = trial % 8 == 0 ? 0xFFFF : random() & 0xFFFF;
      const int n = 1 + random() % 80;
      std::vector<std::int32_t> index(n), weight(n), samples(n), visible(n);
      // Dense taps start anywhere and step 0 or 1 voxel, so they run into the right edge too.
      int tap = static_cast<int>(random() % (nx - 1));
      for (int k = 0; k < n; ++k) {
        if (dense) {
          tap = std::min(tap + static_cast<int>(random() % 2), nx - 2);
          index[k] = tap;
        } else {
          index[k] = random() % (nx - 1);
        }
        weight[k] = random() % 8 == 0 ? one : static_cast<std::int32_t>(random() % one);
      }
      const std::int32_t wy = trial % 5 == 0 ? one : static_cast<std::int32_t>(random() % one);
      const std::size_t count = hw::sample_ray_row(
          rows.data(), nx, index.data(), weight.data(), wy, weight_bits, tables.rgba,
          with_runs ? runs : table_only, samples.data(), visible.data(), n);
      std::vector<std::int32_t> want_visible;
      for (int k = 0; k < n; ++k) {
        const std::uint16_t* at = rows.data() + index[k];
        const std::uint32_t want =
            hw::sample_voxels(at[0], at[1], at[nx], at[nx + 1], weight[k], wy, f);
        ASSERT_EQ(static_cast<std::uint32_t>(samples[k]), want)
            << "weight_bits " << weight_bits << " ray " << k;
        if (tables.rgba[want][3] != 0) want_visible.push_back(k);
      }
      visible.resize(count);
      ASSERT_EQ(visible, want_visible) << "weight_bits " << weight_bits;
    }
  }
}

// The batch shading against shade_sample, sample by sample, over formats at their edges (the
// accumulator narrower and wider than colour times alpha, every normal width), random tables and
// registers, random gradients of every magnitude, and two gradients chosen for the two places a
// double estimate must be corrected: (536870909, 34606, 44985) has the squared length 2^58 - 2,
// whose double rounds up to 2^58 (the highest bit), and (23170^2, 23170, 23170) has
// 4 (r^2 - 1), r = 23170^2 + 1, under the square root, whose double root is 2r, one too many.
TEST(FixedHelpers, VectorShadingEqualsTheScalarKernel) {
  std::mt19937_64 random(23);
  auto tables = std::make_unique<hw::ShaderTables>();
  struct Widths {
    int normal, colour, alpha, accum, reflectance;
  };
  const Widths widths[] = {{10, 12, 12, 16, 12}, {3, 4, 4, 24, 4},    {14, 16, 16, 6, 16},
                           {9, 8, 12, 10, 7},    {12, 16, 4, 24, 16}, {5, 6, 16, 8, 12}};
  const std::int32_t edges[][3] = {{536870909, 34606, 44985},
                                   {536848900, 23170, 23170},
                                   {0, 0, 0},
                                   {1, 0, 0},
                                   {0, -1, 0},
                                   {-536870912, 536870911, -536870912},
                                   {3, -4, 12}};
  long long checked = 0;
  for (const Widths& w : widths) {
    hw::Formats f = hw::kDefaultFormats;
    f.normal_bits = w.normal, f.colour_bits = w.colour, f.alpha_bits = w.alpha;
    f.accum_bits = w.accum, f.reflectance_bits = w.reflectance;
    for (int i = 0; i < (1 << f.voxel_bits); ++i) {
      for (int c = 0; c < 3; ++c) tables->rgba[i][c] = random() & hw::full_scale(f.colour_bits);
      tables->rgba[i][3] = 1 + random() % hw::full_scale(f.alpha_bits);
    }
    for (int i = 0; i < (1 << f.normal_bits); ++i) {
      for (int c = 0; c < 2; ++c) {
        tables->reflectance[i][c] = random() & hw::full_scale(f.reflectance_bits);
      }
    }
    for (int trial = 0; trial < 60; ++trial) {
      hw::ShaderRegisters regs;
      const bool unit_scale = trial % 3 == 0;
      double light[3] = {0, 0, 0};
      if (trial % 4 == 1) {
        light[trial % 3] = trial % 8 < 4 ? 1.0 : -1.0;
      } else {
        double length = 0;
        for (double& l : light) l = static_cast<double>(random() % 2001) / 1000.0 - 1.0;
        for (double l : light) length += l * l;
        for (double& l : light) l /= length > 0 ? std::sqrt(length) : 1.0;
      }
      for (int a = 0; a < 3; ++a) {
        regs.light[a] = static_cast<std::int32_t>(std::lround(light[a] * (1 << 14)));
        regs.anisotropy[a] =
            unit_scale ? 1 << 15 : static_cast<std::int32_t>(1 + random() % (1 << 15));
      }
      regs.fade_reciprocal = hw::fade_reciprocal_of(
          trial % 5 == 0 ? 1 : static_cast<std::int64_t>(1 + random() % (1 << 20)));
      const int n = 1 + static_cast<int>(random() % 70);
      std::vector<std::int32_t> sample(n), gradient[3];
      for (auto& g : gradient) g.resize(n);
      for (int k = 0; k < n; ++k) {
        sample[k] = static_cast<std::int32_t>(random() % (1 << f.voxel_bits));
        const int magnitude = static_cast<int>(random() % 30);  // up to 2^29: 16-bit voxels
        for (int c = 0; c < 3; ++c) {
          const std::int64_t span = std::int64_t{1} << magnitude;
          gradient[c][k] =
              static_cast<std::int32_t>(static_cast<std::int64_t>(random() % (2 * span)) - span);
          if (unit_scale && k < 7) gradient[c][k] = edges[k][c];
        }
      }
      std::vector<std::uint32_t> colour[4];
      for (auto& c : colour) c.resize(n);
      hw::ShadeBatch batch;
      batch.sample = sample.data();
      for (int c = 0; c < 3; ++c) batch.gradient[c] = gradient[c].data();
      for (int c = 0; c < 4; ++c) batch.colour[c] = colour[c].data();
      hw::shade_ray_row(batch, *tables, regs, f, static_cast<std::size_t>(n));
      for (int k = 0; k < n; ++k) {
        const std::int32_t g[3] = {gradient[0][k], gradient[1][k], gradient[2][k]};
        const hw::Rgba16 want =
            hw::shade_sample(static_cast<std::uint32_t>(sample[k]), g, *tables, regs, f);
        const std::uint32_t got[4] = {colour[0][k], colour[1][k], colour[2][k], colour[3][k]};
        const std::uint32_t expected[4] = {want.r, want.g, want.b, want.a};
        for (int c = 0; c < 4; ++c) {
          ASSERT_EQ(got[c], expected[c])
              << "normal_bits " << w.normal << " accum_bits " << w.accum << " sample " << k
              << " channel " << c << " gradient " << g[0] << "," << g[1] << "," << g[2];
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 6 * 60);
}

// The batch shader's corrected double estimate of the highest bit against the exact one, on
// the values where a double rounds across a power of two, and random values of every magnitude.
TEST(FixedHelpers, VectorHighestBitEqualsTheExactOne) {
  std::mt19937_64 random(31);
  std::vector<std::uint64_t> x;
  for (int b = 1; b < 63; ++b) {
    const std::uint64_t p = std::uint64_t{1} << b;
    for (std::uint64_t d : {std::uint64_t{0}, std::uint64_t{1}, std::uint64_t{2}, std::uint64_t{3},
                            std::uint64_t{40}}) {
      if (d < p) x.push_back(p - d), x.push_back(p + d);
    }
  }
  for (int i = 0; i < 3000; ++i) x.push_back((random() >> (1 + random() % 62)) | 1);
  const std::size_t n = x.size();
  std::vector<std::int64_t> top(n);
  hw::shading_highest_bits(x.data(), top.data(), n);
  for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(top[k], hw::highest_bit(x[k])) << x[k];
  EXPECT_GT(n, 3000u);
}

// Front to back, the rays that still sample and their taps, against opacity_through ray by ray,
// for every buffer width (the vector path holds to 16 bits, the scalar one past it).
// The golden frame's separable merge equals the resampler kernel's nine-tap windows, ray for
// ray: windows at every offset against the source (centres inside, at and beyond its edges,
// either continuation shift), bands of rows, values up to full scale.
TEST(FixedHelpers, SeparableMergeEqualsTheKernel) {
  std::mt19937 rng(77);
  std::printf("seed 77\n");
  for (int trial = 0; trial < 400; ++trial) {
    hw::Formats f = hw::kDefaultFormats;
    f.accum_bits = std::uniform_int_distribution<int>(8, 30)(rng);
    std::uniform_int_distribution<int> count(1, 24), offset(-20, 20), shift(0, 1);
    const hw::WindowAxis src_x{offset(rng), count(rng)}, src_y{offset(rng), count(rng)};
    const hw::WindowAxis dst_x{offset(rng), count(rng)}, dst_y{offset(rng), count(rng)};
    const int shift_x = shift(rng), shift_y = shift(rng);
    std::vector<hw::Rgba16> src(static_cast<std::size_t>(src_x.count) * src_y.count);
    const std::uint32_t max = static_cast<std::uint32_t>(hw::full_scale(f.accum_bits));
    std::uniform_int_distribution<std::uint32_t> value(0, max);
    for (hw::Rgba16& r : src) {
      // A quarter of the rays at full scale, where a wrong sum would saturate.
      const bool full = (rng() & 3) == 0;
      r = {full ? max : value(rng), value(rng), full ? max : value(rng), value(rng)};
    }
    const std::size_t n = static_cast<std::size_t>(dst_x.count) * dst_y.count;
    std::vector<hw::Rgba16> want(n), got(n, hw::Rgba16{1, 1, 1, 1});
    hw::bartlett_merge_rows(src.data(), src_x, src_y, shift_x, shift_y, want.data(), dst_x, dst_y,
                            0, dst_y.count, f);
    // Two bands, split at a random row, as two threads would write them.
    const int cut = std::uniform_int_distribution<int>(0, dst_y.count)(rng);
    hw::bartlett_merge_rows_separable(src.data(), src_x, src_y, shift_x, shift_y, got.data(), dst_x,
                                      dst_y, 0, cut, f);
    hw::bartlett_merge_rows_separable(src.data(), src_x, src_y, shift_x, shift_y, got.data(), dst_x,
                                      dst_y, cut, dst_y.count, f);
    for (std::size_t k = 0; k < n; ++k) {
      ASSERT_TRUE(got[k].r == want[k].r && got[k].g == want[k].g && got[k].b == want[k].b &&
                  got[k].a == want[k].a)
          << "trial " << trial << " ray " << k << " of " << dst_x.count << "x" << dst_y.count
          << ": " << got[k].r << "," << got[k].g << "," << got[k].b << "," << got[k].a
          << " against " << want[k].r << "," << want[k].g << "," << want[k].b << "," << want[k].a;
    }
  }
}

TEST(FixedHelpers, VectorLiveRaysEqualTheScalarTest) {
  std::mt19937 random(5);
  for (int accum_bits = 6; accum_bits <= 24; ++accum_bits) {
    hw::Formats f = hw::kDefaultFormats;
    f.accum_bits = accum_bits;
    const std::uint32_t max = static_cast<std::uint32_t>(hw::full_scale(accum_bits));
    for (int trial = 0; trial < 30; ++trial) {
      const int n = 1 + random() % 100;
      std::vector<std::uint32_t> in_front(n);
      std::vector<hw::Rgba16> buffer(n);
      std::vector<std::int32_t> index(n), weight(n), rays(n), live_index(n), live_weight(n);
      for (int k = 0; k < n; ++k) {
        in_front[k] = trial % 6 == 0 ? max : random() % (max + 1);
        buffer[k].a = trial % 7 == 0 ? max : random() % (max + 1);
        buffer[k].r = random();  // the other channels must not matter
        index[k] = static_cast<std::int32_t>(random() % 4096);
        weight[k] = static_cast<std::int32_t>(random() % 4097);
      }
      const std::uint32_t termination = trial % 5 == 0 ? max + 1 : random() % (max + 2);
      const std::size_t count =
          hw::live_ray_taps(in_front.data(), buffer.data(), termination, f, index.data(),
                            weight.data(), rays.data(), live_index.data(), live_weight.data(), n);
      std::size_t want = 0;
      for (int k = 0; k < n; ++k) {
        if (hw::opacity_through(in_front[k], buffer[k].a, f) >= termination) continue;
        ASSERT_LT(want, count) << "accum_bits " << accum_bits;
        ASSERT_EQ(rays[want], k) << "accum_bits " << accum_bits;
        ASSERT_EQ(live_index[want], index[k]);
        ASSERT_EQ(live_weight[want], weight[k]);
        ++want;
      }
      ASSERT_EQ(count, want) << "accum_bits " << accum_bits;
    }
  }
}

// The golden output is frozen: speed work on the C simulation must leave every bit where it
// was. These are the content hashes `erp render --precision fixed --stats` printed for these
// views once the shader's normalisation became a seed table and a Newton step (the unshaded
// frame's are still those of commit 85590cf, before the golden frame streamed its slices).
TEST(Golden, ContentHashesAreThoseOfTheFrozenEngine) {
  struct Pinned {
    const char* what;
    std::string source;
    std::optional<Vec3> eye, look_at, up;
    double fov;
    Method method;
    Order order;
    Shading shading;
    std::uint64_t baseplane, image;
  };
  const std::string ch2 = "/usr/share/mricron/templates/ch2.nii.gz";
  const Vec3 paper_eye{128, 128, -128}, centre{128, 128, 128}, small_eye{32, 32, -60},
      small_centre{32, 32, 32};
  const Method er = Method::kEr;
  const Order b2f = Order::kBackToFront, f2b = Order::kFrontToBack;
  const Shading phong = Shading::kPhong;
  // clang-format off
  const Pinned pinned[] = {
    {"paper b2f", "checker:256:5", paper_eye, centre, {}, 90, er, b2f, phong,
     0x4ffb845bc45f558cull, 0xc0e1d8fe67aed18dull},
    {"paper f2b", "checker:256:5", paper_eye, centre, {}, 90, er, f2b, phong,
     0x11646bd2cca5a0a5ull, 0xb62b46aac9256325ull},
    {"paper unshaded", "checker:256:5", paper_eye, centre, {}, 90, er, b2f, Shading::kNone,
     0x6f7d971c6a71647eull, 0x57e1037579ccd336ull},
    {"beyond +x", "checker:256:5", Vec3{384, 128, 128}, centre, {}, 90, er, b2f, phong,
     0x71b1e4f1ad956ce0ull, 0x3b3a9e5bcfa7395aull},
    {"beyond -y f2b", "checker:256:5", Vec3{128, -128, 128}, centre, Vec3{0, 0, 1}, 90, er, f2b,
     phong, 0x7dcaeb0fef338f66ull, 0x70f5402597354899ull},
    {"undersampling", "checker:64:3", small_eye, small_centre, {}, 60, Method::kUnder, b2f, phong,
     0x0df2a70cf619a8e5ull, 0xa54a783d3e3e355dull},
    {"oversampling", "checker:64:3", small_eye, small_centre, {}, 60, Method::kOver, b2f, phong,
     0x1be5cb1b55209193ull, 0x7d58b71ef8709bfbull},
    {"Colin27 from -z", ch2, Vec3{90, 108, -216}, Vec3{90, 108, 90}, Vec3{0, -1, 0}, 60, er, b2f,
     phong, 0x1e3bccb80185cc77ull, 0x5ae0d96ade4deedaull},
    {"Colin27 -x side f2b", ch2, Vec3{-150, 108, 90}, Vec3{90, 108, 90}, Vec3{0, 0, -1}, 70, er,
     f2b, phong, 0x65b9be300c2be28cull, 0x80ac71c7240a5811ull},
  };
  // clang-format on
  ThreadPool pool(2);
  for (const Pinned& p : pinned) {
    SceneRequest req;
    (p.source.find('/') == std::string::npos ? req.phantom : req.volume_path) = p.source;
    req.eye = p.eye, req.look_at = p.look_at, req.up = p.up;
    if (p.fov > 0) req.fov_deg = p.fov;
    const bool small = p.source == "checker:64:3";
    req.width = req.height = small ? 128 : 512;
    RenderOptions opt;
    opt.method = p.method, opt.order = p.order, opt.shading = p.shading;
    const auto g = host::render_golden_frame(load_scene(req), opt, hw::kDefaultFormats, pool);
    EXPECT_EQ(g.baseplane_hash(), p.baseplane) << p.what;
    EXPECT_EQ(g.image_hash(), p.image) << p.what;
  }
}

}  // namespace
}  // namespace erp
