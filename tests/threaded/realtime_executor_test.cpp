#include <gtest/gtest.h>

#include <atomic>

#include "core/realtime_executor.hpp"

namespace mba {
namespace {

// The executor runs modules on threads of their own; these tests check that
// they run and stop, not how fast (speed lives in bench/).
TEST(RealTimeExecutor, RunsEveryModuleConcurrentlyUntilStopped) {
  const WallClock clock;
  RealTimeExecutor executor{clock};
  std::atomic<int> a{0};
  std::atomic<int> b{0};
  executor.add({"a", std::chrono::milliseconds(1), [&](TimePoint) { ++a; }});
  executor.add({"b", std::chrono::milliseconds(2), [&](TimePoint) { ++b; }});
  executor.start();
  EXPECT_TRUE(executor.running());
  while (a < 3 || b < 3) clock.sleep_until(clock.now() + std::chrono::milliseconds(1));
  executor.stop();
  const int after = a;
  clock.sleep_until(clock.now() + std::chrono::milliseconds(10));
  EXPECT_EQ(a, after) << "no tick after stop()";
  EXPECT_FALSE(executor.running());
}

TEST(RealTimeExecutor, AFailingModuleStopsAllAndItsErrorReachesStop) {
  const WallClock clock;
  RealTimeExecutor executor{clock};
  std::atomic<int> ticks{0};
  executor.add({"bad", std::chrono::milliseconds(1), [&](TimePoint) {
                  if (++ticks == 3) throw std::runtime_error("sensor unplugged");
                }});
  executor.add({"other", std::chrono::milliseconds(1), [](TimePoint) {}});
  executor.start();
  while (ticks < 3) clock.sleep_until(clock.now() + std::chrono::milliseconds(1));
  EXPECT_THROW(executor.stop(), std::runtime_error);
  EXPECT_EQ(ticks, 3);
}

TEST(RealTimeExecutor, RefusesChangesWhileRunning) {
  const WallClock clock;
  RealTimeExecutor executor{clock};
  executor.add({"m", std::chrono::milliseconds(5), [](TimePoint) {}});
  EXPECT_THROW(executor.add({"zero", Duration{0}, [](TimePoint) {}}), std::invalid_argument);
  executor.start();
  EXPECT_THROW(executor.add({"late", std::chrono::milliseconds(5), [](TimePoint) {}}), std::logic_error);
  EXPECT_THROW(executor.start(), std::logic_error);
  executor.stop();
}

}  // namespace
}  // namespace mba
