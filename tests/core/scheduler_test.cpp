#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/simulated_scheduler.hpp"

namespace mba {
namespace {

using ::testing::ElementsAre;

TEST(SimulatedScheduler, TicksEachModuleAtItsOwnRate) {
  ManualClock clock;
  SimulatedScheduler s{clock};
  std::vector<double> fast;
  std::vector<double> slow;
  s.add({"fast", seconds(0.1), [&](TimePoint t) { fast.push_back(to_seconds(t)); }});
  s.add({"slow", seconds(0.4), [&](TimePoint t) { slow.push_back(to_seconds(t)); }, seconds(0.2)});
  s.run_until(at_seconds(1.0));
  EXPECT_EQ(fast.size(), 11U);  // 0.0, 0.1, ..., 1.0
  EXPECT_DOUBLE_EQ(fast.back(), 1.0);
  EXPECT_THAT(slow, ElementsAre(0.2, 0.6, 1.0));
  EXPECT_EQ(s.ticks_of("fast"), 11U);
  EXPECT_EQ(clock.now(), at_seconds(1.0));
}

TEST(SimulatedScheduler, SimultaneousTicksRunInTheOrderModulesWereAdded) {
  ManualClock clock;
  SimulatedScheduler s{clock};
  std::vector<std::string> order;
  s.add({"b", seconds(0.5), [&](TimePoint) { order.push_back("b"); }});
  s.add({"a", seconds(0.25), [&](TimePoint) { order.push_back("a"); }});
  s.after_each_tick([&](TimePoint) { order.push_back("|"); });
  s.run_until(at_seconds(0.5));
  EXPECT_THAT(order, ElementsAre("b", "|", "a", "|", "a", "|", "b", "|", "a", "|"));
}

TEST(SimulatedScheduler, ContinuesWhereItStoppedAndLeavesTheClockAtTheEnd) {
  ManualClock clock;
  SimulatedScheduler s{clock};
  int ticks = 0;
  s.add({"m", seconds(1), [&](TimePoint) { ++ticks; }});
  s.run_until(at_seconds(2.5));
  EXPECT_EQ(ticks, 3);
  EXPECT_EQ(clock.now(), at_seconds(2.5));
  s.run_until(at_seconds(4));
  EXPECT_EQ(ticks, 5);
}

TEST(SimulatedScheduler, ATickMayStopTheRun) {
  ManualClock clock;
  SimulatedScheduler s{clock};
  s.add({"m", seconds(1), [&](TimePoint t) {
           if (t == at_seconds(3)) s.request_stop();
         }});
  s.run_until(at_seconds(100));
  EXPECT_EQ(clock.now(), at_seconds(3));
  EXPECT_TRUE(s.stop_requested());
}

TEST(SimulatedScheduler, RefusesBadModules) {
  ManualClock clock;
  SimulatedScheduler s{clock};
  EXPECT_THROW(s.add({"zero", Duration{0}, [](TimePoint) {}}), std::invalid_argument);
  EXPECT_THROW(s.add({"phase", seconds(1), [](TimePoint) {}, seconds(-1)}), std::invalid_argument);
  EXPECT_THROW(s.add({"none", seconds(1), nullptr}), std::invalid_argument);
}

TEST(SimulatedScheduler, AModuleAddedLateStartsNow) {
  ManualClock clock;
  SimulatedScheduler s{clock};
  s.run_until(at_seconds(5));
  std::vector<double> t;
  s.add({"late", seconds(1), [&](TimePoint now) { t.push_back(to_seconds(now)); }});
  s.run_until(at_seconds(6));
  EXPECT_THAT(t, ElementsAre(5.0, 6.0));
}

}  // namespace
}  // namespace mba
