// Sections: a frame cut into strips of baseplane rows, each strip rendered alone by the golden
// model with its regions' windows cut to the rows it needs, gives the unsectioned baseplane
// byte for byte, in both orders, with the eye beyond each face, for any strip count.
#include <gtest/gtest.h>

#include <string>

#include "host/golden_frame.h"
#include "host/registers.h"
#include "host/sections.h"
#include "reference/error.h"
#include "reference/frame.h"

namespace erp {
namespace {

Scene checker(int size) {
  SceneRequest req;
  req.phantom = "checker:" + std::to_string(size);
  req.width = req.height = 96;
  return load_scene(req);
}

struct Prepared {
  FrameSetup frame;
  hw::FrameRegisters regs;
  std::unique_ptr<hw::ShaderTables> tables;
};

Prepared setup_of(const Scene& s, const RenderOptions& opt, ThreadPool& pool) {
  Prepared u{prepare_frame(s, opt, pool), {}, nullptr};
  u.regs = host::make_registers(u.frame.plan, u.frame.camera, opt, hw::kDefaultFormats);
  u.tables = host::make_tables(u.frame.tf, opt.phong, hw::kDefaultFormats);
  return u;
}

hw::RayWindow whole(const Prepared& u, ThreadPool& pool) {
  host::SliceRing ring(u.frame.volume, hw::kDefaultFormats);
  RenderResult r;
  return host::render_baseplane(u.regs, *u.tables, ring, pool, r);
}

// Each strip alone, its own rows copied into the baseplane.
hw::RayWindow sectioned(const Prepared& u, int sections, ThreadPool& pool, long long* samples) {
  const int columns = u.regs.regions[0].x.count;
  hw::RayWindow out(static_cast<std::size_t>(columns) * u.regs.regions[0].y.count);
  for (const host::Section& s : host::plan_sections(u.regs, sections)) {
    host::SliceRing ring(u.frame.volume, hw::kDefaultFormats);
    RenderResult r;
    const hw::RayWindow strip = host::render_baseplane(s.regs, *u.tables, ring, pool, r);
    *samples += r.samples;
    for (int ky = 0; ky < s.rows; ++ky) {
      std::copy_n(&strip[static_cast<std::size_t>(s.rows_from + ky) * columns], columns,
                  &out[static_cast<std::size_t>(s.rows_to + ky) * columns]);
    }
  }
  return out;
}

long long differing(const hw::RayWindow& a, const hw::RayWindow& b) {
  long long n = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    n += a[k].r != b[k].r || a[k].g != b[k].g || a[k].b != b[k].b || a[k].a != b[k].a;
  }
  return n;
}

TEST(Sections, HaloSpansFollowTheResampler) {
  // A merge into rows 3..5 reads 2*3 - 1 - 1 .. 2*5 - 1 + 1; a split of rows 4..7 reads the
  // parents (4 + 1) / 2 .. (7 + 1) / 2 (+ 0: 8 is even).
  EXPECT_EQ(host::merge_taps({3, 5}, 1).first, 4);
  EXPECT_EQ(host::merge_taps({3, 5}, 1).last, 10);
  EXPECT_EQ(host::split_parents({4, 7}, 1).first, 2);
  EXPECT_EQ(host::split_parents({4, 7}, 1).last, 4);
  EXPECT_EQ(host::split_parents({4, 6}, 0).last, 3);  // 6: its parents are 3 and 3
  EXPECT_EQ(host::split_parents({-3, 5}, 0).first, -2);
}

TEST(Sections, EveryStripCountGivesTheWholeBaseplane) {
  ThreadPool pool(2);
  const Scene base = checker(32);
  // The eye beyond each face, and beyond two at once.
  // Near enough for two region boundaries or more.
  const Vec3 eyes[7] = {{15.5, 15.5, -12}, {15.5, 15.5, 43}, {-12, 15.2, 15.8}, {43, 15.8, 15.2},
                        {15.2, -12, 15.8}, {15.8, 43, 15.2}, {-14, 15.5, 40}};
  int checked = 0;
  for (Order order : {Order::kBackToFront, Order::kFrontToBack}) {
    for (int e = 0; e < 7; ++e) {
      Scene s = base;
      s.view.eye = eyes[e];
      s.view.look_at = {15.5, 15.5, 15.5};
      s.view.up = e == 4 || e == 5 ? Vec3{0, 0, 1} : Vec3{0, -1, 0};
      s.view.fov_deg = 80;
      RenderOptions opt;
      opt.order = order;
      const Prepared u = setup_of(s, opt, pool);
      ASSERT_GE(u.regs.regions.size(), 2u) << "the view must cross a region boundary";
      const hw::RayWindow want = whole(u, pool);
      for (int sections : {1, 2, 3, 5, 8}) {
        long long samples = 0;
        const hw::RayWindow got = sectioned(u, sections, pool, &samples);
        EXPECT_EQ(differing(got, want), 0)
            << sections << " sections, eye " << e << (order == Order::kFrontToBack ? " f2b" : "");
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 70);
}

TEST(Sections, StripsOverlapOnlyByTheirHalo) {
  ThreadPool pool(1);
  Scene s = checker(32);
  RenderOptions opt;
  const Prepared u = setup_of(s, opt, pool);
  const std::vector<host::Section> strips = host::plan_sections(u.regs, 4);
  int own = 0;
  for (const host::Section& strip : strips) own += strip.rows;
  EXPECT_EQ(own, u.regs.regions[0].y.count);
  for (std::size_t i = 0; i < u.regs.regions.size(); ++i) {
    int total = 0;
    for (const host::Section& strip : strips) total += strip.regs.regions[i].y.count;
    // Each inner edge adds at most 2^i - 1 rows either side (the merges' taps, doubling).
    const int halo = (1 << i) - 1;
    EXPECT_LE(total, u.regs.regions[i].y.count + 3 * 2 * halo) << "region " << i;
    EXPECT_GE(total, u.regs.regions[i].y.count) << "region " << i;
  }
}

TEST(Sections, MoreStripsThanRowsIsRefused) {
  ThreadPool pool(1);
  const Prepared u = setup_of(checker(32), {}, pool);
  EXPECT_THROW(host::plan_sections(u.regs, u.regs.regions[0].y.count + 1), InputError);
  EXPECT_THROW(host::plan_sections(u.regs, 0), InputError);
}

}  // namespace
}  // namespace erp
