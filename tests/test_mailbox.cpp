// The ring's mailbox (tlm/timed_channel.h): bounded, its high-water mark measured, and a second
// message under a key it still holds is a model error rather than a silent overwrite.
#include <gtest/gtest.h>

#include "tlm/timed_channel.h"

namespace erp::tlm_model {
namespace {

class MailboxTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // A model error throws here instead of aborting the process.
    sc_core::sc_report_handler::set_actions(sc_core::SC_FATAL, sc_core::SC_THROW);
  }
  Stamp at_zero() const { return {sc_core::SC_ZERO_TIME, sc_core::SC_ZERO_TIME}; }
};

TEST_F(MailboxTest, KeepsItsHighWaterMark) {
  Mailbox<int> box("box", 4);
  box.deliver(1, 0, 10, at_zero());
  box.deliver(1, 1, 11, at_zero());
  box.deliver(2, 0, 20, at_zero());
  EXPECT_EQ(box.high_water(), 3);
  EXPECT_EQ(box.capacity(), 4);
  box.reset_high_water();
  EXPECT_EQ(box.high_water(), 3);  // what it still holds
}

TEST_F(MailboxTest, ASecondMessageUnderAHeldKeyIsAnError) {
  Mailbox<int> box("box", 4);
  box.deliver(7, 2, 1, at_zero());
  EXPECT_THROW(box.deliver(7, 2, 2, at_zero()), sc_core::sc_report);
  box.deliver(7, 3, 3, at_zero());  // another sender, another key
  EXPECT_EQ(box.high_water(), 2);
}

TEST_F(MailboxTest, GoingPastItsCapacityIsAnError) {
  Mailbox<int> box("box", 2);
  box.deliver(1, 0, 1, at_zero());
  box.deliver(1, 1, 2, at_zero());
  EXPECT_THROW(box.deliver(2, 0, 3, at_zero()), sc_core::sc_report);
  EXPECT_EQ(box.high_water(), 2);
}

}  // namespace
}  // namespace erp::tlm_model
