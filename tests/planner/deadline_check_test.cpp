#include <gtest/gtest.h>

#include "planner/deadline_check.hpp"

namespace mba::planner {
namespace {

TEST(DeadlineCheck, NoJobsAreAlwaysInTime) { EXPECT_TRUE(deadlines_can_be_met({}, 0.0)); }

TEST(DeadlineCheck, TwoJobsThatFitOneAfterTheOther) {
  // 60 + 60 s inside [0, 120]: exactly enough.
  EXPECT_TRUE(deadlines_can_be_met({{0, 60, 120}, {0, 60, 120}}, 0.0));
  // One job due a second earlier: it goes first.
  EXPECT_TRUE(deadlines_can_be_met({{0, 60, 119}, {0, 60, 120}}, 0.0));
  // Both a second earlier: no order fits.
  EXPECT_FALSE(deadlines_can_be_met({{0, 60, 119}, {0, 60, 119}}, 0.0));
}

TEST(DeadlineCheck, TheMachineIsBusyUntilItIsAvailable) {
  EXPECT_TRUE(deadlines_can_be_met({{0, 30, 100}}, 70.0));
  EXPECT_FALSE(deadlines_can_be_met({{0, 30, 100}}, 71.0));
}

TEST(DeadlineCheck, ReleaseTimesLeaveIdleGaps) {
  // The second job cannot start before 200: it ends at 250 at the earliest.
  EXPECT_TRUE(deadlines_can_be_met({{0, 10, 50}, {200, 50, 250}}, 0.0));
  EXPECT_FALSE(deadlines_can_be_met({{0, 10, 50}, {200, 50, 249}}, 0.0));
}

TEST(DeadlineCheck, TheUrgentJobInterruptsALongOne) {
  // Without interruption no order works (long first: the short one ends at
  // 101 > 60; short first: it waits for 50, the long one ends at 151 >
  // 120); with it, the long one runs 0-50 and 60-110. The check is a
  // relaxation, so it answers yes: it may only say no when nothing fits.
  EXPECT_TRUE(deadlines_can_be_met({{0, 100, 120}, {50, 10, 60}}, 0.0));
  // Even with interruption 110 s of work do not fit before 100.
  EXPECT_FALSE(deadlines_can_be_met({{0, 100, 100}, {50, 10, 60}}, 0.0));
}

}  // namespace
}  // namespace mba::planner
