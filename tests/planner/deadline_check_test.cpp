#include <gtest/gtest.h>

#include <limits>
#include <vector>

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

constexpr double kForGood = std::numeric_limits<double>::infinity();

TEST(WorkInWindows, OneResourceOpenForGoodIsTheRuleAbove) {
  const std::vector<std::vector<OpenInterval>> open{{{0, kForGood}}};
  EXPECT_TRUE(work_fits_in_windows({{0, 60, 120, 1}, {0, 60, 120, 1}}, open));
  EXPECT_FALSE(work_fits_in_windows({{0, 60, 119, 1}, {0, 60, 119, 1}}, open));
  EXPECT_TRUE(work_fits_in_windows({{0, 100, 120, 1}, {50, 10, 60, 1}}, open));
  EXPECT_FALSE(work_fits_in_windows({{0, 100, 100, 1}, {50, 10, 60, 1}}, open));
}

TEST(WorkInWindows, ResourcesWorkOnlyWhileOpen) {
  // 60 s of work; one resource open 10-50, another 30-50.1: 60.1 s in all.
  const std::vector<std::vector<OpenInterval>> two{{{10, 50}}, {{30, 50.1}}};
  EXPECT_TRUE(work_fits_in_windows({{0, 20, kForGood, 3}, {0, 20, kForGood, 3}, {0, 20, kForGood, 3}}, two));
  // The same work for the first resource alone: 40 s open, and no later window.
  EXPECT_FALSE(work_fits_in_windows({{0, 20, kForGood, 1}, {0, 20, kForGood, 1}, {0, 20, kForGood, 1}}, two));
  // Released at 25, the work has 25 + 20.1 s: not enough for 60.
  EXPECT_FALSE(work_fits_in_windows({{25, 20, kForGood, 3}, {25, 20, kForGood, 3}, {25, 20, kForGood, 3}}, two));
}

TEST(WorkInWindows, WindowsAfterTheDeadlineDoNotCount) {
  // Open 0-10 and 100-200: 15 s of work due by 50 meets 10 s of window.
  const std::vector<std::vector<OpenInterval>> gaps{{{0, 10}, {100, 200}}};
  EXPECT_FALSE(work_fits_in_windows({{0, 15, 50, 1}}, gaps));
  EXPECT_TRUE(work_fits_in_windows({{0, 15, 110, 1}}, gaps));
  // Two jobs due at different times: each alone fits, together the first
  // window is too short for both of the early ones.
  EXPECT_TRUE(work_fits_in_windows({{0, 6, 50, 1}, {0, 90, 200, 1}}, gaps));
  EXPECT_FALSE(work_fits_in_windows({{0, 6, 50, 1}, {0, 6, 50, 1}, {0, 90, 200, 1}}, gaps));
}

}  // namespace
}  // namespace mba::planner
