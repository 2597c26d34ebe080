// A ring link's schedule: a message takes the first free clocks at or after its first word,
// filling the gaps earlier reservations left, in whatever order the messages were reserved.
#include <gtest/gtest.h>

#include "tlm/link_schedule.h"

namespace erp {
namespace {

using sc_core::SC_NS;
using sc_core::sc_time;

const sc_time kClock(5, SC_NS);

sc_time clocks(long long n) { return static_cast<double>(n) * kClock; }

TEST(LinkSchedule, AnIdleLinkSendsAWordAClock) {
  tlm_model::LinkSchedule link;
  const auto span = link.reserve(clocks(10), 4, kClock);
  EXPECT_EQ(span.first, clocks(10));
  EXPECT_EQ(span.last, clocks(14));
}

TEST(LinkSchedule, AMessageWaitsBehindOneAlreadyOnTheLink) {
  tlm_model::LinkSchedule link;
  link.reserve(clocks(0), 10, kClock);
  const auto span = link.reserve(clocks(3), 2, kClock);
  EXPECT_EQ(span.first, clocks(10));
  EXPECT_EQ(span.last, clocks(12));
}

TEST(LinkSchedule, AShortMessageFillsTheGapALaterReservationLeft) {
  tlm_model::LinkSchedule link;
  link.reserve(clocks(100), 50, kClock);  // reserved first, but for later
  const auto early = link.reserve(clocks(20), 30, kClock);
  EXPECT_EQ(early.first, clocks(20));
  EXPECT_EQ(early.last, clocks(50));
  // Too long for the gap before 100: the rest goes after the later message.
  const auto split = link.reserve(clocks(90), 20, kClock);
  EXPECT_EQ(split.first, clocks(90));
  EXPECT_EQ(split.last, clocks(160));
  // The link is now busy from 20 to 50 and from 90 to 160: 20 clocks before, 5 after 50.
  const auto around = link.reserve(clocks(0), 25, kClock);
  EXPECT_EQ(around.first, clocks(0));
  EXPECT_EQ(around.last, clocks(55));
}

TEST(LinkSchedule, ClearedItIsIdleAgain) {
  tlm_model::LinkSchedule link;
  link.reserve(clocks(0), 100, kClock);
  link.clear();
  EXPECT_EQ(link.reserve(clocks(0), 1, kClock).first, clocks(0));
}

}  // namespace
}  // namespace erp
