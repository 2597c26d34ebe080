// The transfer function's live ranges: the renderer composites only the samples they admit, so
// every sample with opacity above zero must fall in one of them.
#include <gtest/gtest.h>

#include <cmath>

#include "reference/transfer_function.h"

namespace erp {
namespace {

constexpr float kScale = TransferFunction::kTableSize - 1;

bool admitted(const TransferFunction::LiveRanges& live, float v) {
  const float f = v * kScale;
  for (int k = 0; k < live.count; ++k) {
    if (f >= live.lo[k] && f < live.hi[k]) return true;
  }
  return false;
}

// Values on both sides of every table entry and across each cell, plus far outside [0, 1].
std::vector<float> probes() {
  std::vector<float> v = {-1e30f, -2.0f, -1e-7f, 2.0f, 1e30f};
  for (int i = 0; i < TransferFunction::kTableSize; ++i) {
    const float at = static_cast<float>(i) / kScale;
    v.push_back(at);
    v.push_back(std::nextafter(at, -1.0f));
    v.push_back(std::nextafter(at, 2.0f));
    for (int q = 1; q < 4; ++q) v.push_back((static_cast<float>(i) + 0.25f * q) / kScale);
  }
  return v;
}

void expect_every_opaque_sample_admitted(const TransferFunction& tf) {
  const TransferFunction::LiveRanges& live = tf.live_ranges();
  ASSERT_LE(live.count, TransferFunction::kMaxLiveRanges);
  int opaque = 0;
  for (float v : probes()) {
    if (tf.lookup(v).a > 0) {
      ++opaque;
      ASSERT_TRUE(admitted(live, v)) << "opacity " << tf.lookup(v).a << " at v = " << v;
    }
  }
  EXPECT_GT(opaque, 0);
}

TEST(TransferFunction, PresetsAdmitEveryOpaqueSampleAndRefuseEmptySpace) {
  for (const char* name : {"checker", "ct", "mri"}) {
    SCOPED_TRACE(name);
    const TransferFunction tf = TransferFunction::from_spec(name);
    expect_every_opaque_sample_admitted(tf);
    // Intensity zero is empty space in every preset: it must not be composited at all.
    EXPECT_EQ(tf.lookup(0.0f).a, 0.0f);
    EXPECT_FALSE(admitted(tf.live_ranges(), 0.0f));
  }
}

TEST(TransferFunction, MoreRunsThanRangesMergeWithoutLosingAny) {
  // Seven narrow opaque spikes: more runs than ranges, so gaps have to be merged.
  using P = TransferFunction::Point;
  std::vector<P> points{P{0.0, {0, 0, 0, 0}}};
  for (int k = 1; k <= 7; ++k) {
    const double c = k / 8.0 + (k % 2) * 0.01;  // uneven gaps, so the merge has a choice
    points.push_back(P{c - 0.002, {1, 1, 1, 0}});
    points.push_back(P{c, {1, 1, 1, 0.5f}});
    points.push_back(P{c + 0.002, {1, 1, 1, 0}});
  }
  points.push_back(P{1.0, {0, 0, 0, 0}});
  const TransferFunction tf(points);
  EXPECT_EQ(tf.live_ranges().count, TransferFunction::kMaxLiveRanges);
  expect_every_opaque_sample_admitted(tf);
  EXPECT_FALSE(admitted(tf.live_ranges(), 0.05f));
  EXPECT_FALSE(admitted(tf.live_ranges(), 0.99f));
}

TEST(TransferFunction, OpaqueAtTheEndsAdmitsEverythingBeyondThem) {
  using P = TransferFunction::Point;
  const TransferFunction tf(
      {P{0.0, {1, 0, 0, 1}}, P{0.3, {1, 0, 0, 0}}, P{0.7, {0, 0, 1, 0}}, P{1.0, {0, 0, 1, 1}}});
  EXPECT_EQ(tf.live_ranges().count, 2);
  expect_every_opaque_sample_admitted(tf);
  EXPECT_FALSE(admitted(tf.live_ranges(), 0.5f));
}

}  // namespace
}  // namespace erp
