// The reactive engine with planner calls on threads, as in real-time runs:
// a newer event cancels the call still running, and only its own result
// is used. Runs under ThreadSanitizer in CI.
#include <gtest/gtest.h>

#include <thread>

#include "../reactive/fake_planner.hpp"
#include "paper_problems/robot_problem.hpp"
#include "pddl/parser.hpp"
#include "reactive/reactive_engine.hpp"

namespace mba::reactive {
namespace {

using namespace std::chrono_literals;

const paper::RobotWorld kLine{{"p1", "p2", "p3"}, {{0, 10, 20}, {10, 0, 10}, {20, 10, 0}}, 1.0, 2.0};

Goal delivery(const std::string& id, const std::string& from, const std::string& to) {
  return paper::goals_of(kLine, {"p1", 0.0}, {{paper::DeliveryGoal{id, from, to}}, {}}).front();
}

State at(const std::string& place, double time) { return paper::state_of(kLine, {place, time}); }

pddl::Domain robot_domain() { return pddl::load_domain(std::string(MBA_SOURCE_DIR) + "/domains/mba/domain.pddl"); }

TEST(ReactiveEngineThreaded, ANewerEventCancelsTheRunningCallAndItsResultIsUsed) {
  const auto domain = robot_domain();
  testing::FakePlanner fake;
  fake.delay = 300ms;
  ReactiveEngine engine(domain, fake, EngineOptions{.threaded = true});
  engine.new_goal(delivery("m1", "p2", "p3"), at("p1", 0));
  std::this_thread::sleep_for(50ms);
  engine.new_goal(delivery("m2", "p3", "p1"), at("p1", 0.05));
  EXPECT_EQ(fake.stopped, 1) << "the first call saw its stop";
  // The second call's result arrives when its thread is done.
  for (int i = 0; i < 200 && engine.planning(); ++i) {
    std::this_thread::sleep_for(10ms);
    engine.tick(at("p1", 1.0));
  }
  ASSERT_FALSE(engine.planning());
  ASSERT_NE(engine.current(), nullptr);
  EXPECT_EQ(engine.plan().size(), 7U) << "a plan for both goals";
  EXPECT_GE(fake.calls, 2) << "the cancelled call, the new one (and maybe its improvement)";
}

TEST(ReactiveEngineThreaded, DestroyingTheEngineStopsItsCall) {
  const auto domain = robot_domain();
  testing::FakePlanner fake;
  fake.delay = 10s;
  const auto began = std::chrono::steady_clock::now();
  {
    ReactiveEngine engine(domain, fake, EngineOptions{.threaded = true});
    engine.new_goal(delivery("m1", "p1", "p2"), at("p1", 0));
  }
  EXPECT_LT(std::chrono::steady_clock::now() - began, 2s);
  EXPECT_EQ(fake.stopped, 1);
}

}  // namespace
}  // namespace mba::reactive
