// The benchmark's and the tests' optimum must itself be right: against
// hand-worked cases, and against a brute force over every order of events.
#include "paper_problems/robot_optimum.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

namespace mba::planner {
namespace {

using namespace mba::paper;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Every sequence of get, give and guard events, one message at a time, each
// as early as it can be; the least end over all of them.
double brute_force(const RobotInstance& inst) {
  const auto& w = inst.world;
  const auto index = [&](const std::string& name) {
    return static_cast<std::size_t>(std::ranges::find(w.waypoints, name) - w.waypoints.begin());
  };
  const auto travel = [&](std::size_t a, std::size_t b) { return w.distances[a][b] / w.speed; };
  const std::size_t deliveries = inst.goals.deliveries.size();
  std::vector<int> delivered(deliveries, 0);
  std::vector<int> guarded(inst.goals.guards.size(), 0);
  double best = kInf;
  std::function<void(std::size_t, double, int)> visit = [&](std::size_t at, double t, int carried) {
    const bool done = carried < 0 && std::ranges::all_of(delivered, [](int x) { return x != 0; }) &&
                      std::ranges::all_of(guarded, [](int x) { return x != 0; });
    if (done) best = std::min(best, t);
    for (std::size_t d = 0; d < deliveries; ++d) {
      if (delivered[d] != 0) continue;
      const auto& goal = inst.goals.deliveries[d];
      if (carried < 0) {
        visit(index(goal.from), t + travel(at, index(goal.from)) + w.message_time, static_cast<int>(d));
      } else if (carried == static_cast<int>(d)) {
        delivered[d] = 1;
        visit(index(goal.to), t + travel(at, index(goal.to)) + w.message_time, -1);
        delivered[d] = 0;
      }
    }
    for (std::size_t g = 0; g < guarded.size(); ++g) {
      if (guarded[g] != 0) continue;
      const auto& guard = inst.goals.guards[g];
      const double begin = std::max(t + travel(at, index(guard.place)), guard.start - inst.now.time);
      if (begin + guard.duration > guard.latest_end - inst.now.time) continue;
      guarded[g] = 1;
      visit(index(guard.place), begin + guard.duration, carried);
      guarded[g] = 0;
    }
  };
  visit(index(inst.now.at), 0.0, -1);
  return best;
}

RobotInstance line() {
  // p1 -- 10 m -- p2 -- 10 m -- p3, at 1 m/s, 2 s per message.
  RobotInstance inst;
  inst.world = RobotWorld{{"p1", "p2", "p3"}, {{0, 10, 20}, {10, 0, 10}, {20, 10, 0}}, 1.0, 2.0};
  inst.now = RobotNow{"p1", 0.0, std::nullopt};
  return inst;
}

TEST(RobotOptimum, HandWorkedCases) {
  auto inst = line();
  EXPECT_EQ(optimal_makespan(inst), 0.0) << "nothing to do";
  inst.goals.deliveries.push_back({"m1", "p2", "p3"});
  EXPECT_DOUBLE_EQ(optimal_makespan(inst), 10 + 2 + 10 + 2);
  // A Guard at p3 opening at 100: deliver first, then wait there.
  inst.goals.guards.push_back({"g1", "p3", 100, 50, 400});
  EXPECT_DOUBLE_EQ(optimal_makespan(inst), 150);
  // Its window closing at 149 leaves no order that meets it.
  inst.goals.guards.back().latest_end = 149;
  EXPECT_EQ(optimal_makespan(inst), kInf);
}

TEST(RobotOptimum, GuardsWhileCarryingAMessageWhenThatIsBest) {
  // A message from p1 to p3, and a Guard at p2 that must end by 20: only
  // taking the message along through the Guard meets it. Get at p1 (2), to
  // p2 (12), guard (17), to p3 (27), give (29).
  auto inst = line();
  inst.goals.deliveries.push_back({"m1", "p1", "p3"});
  inst.goals.guards.push_back({"g1", "p2", 0, 5, 20});
  EXPECT_DOUBLE_EQ(optimal_makespan(inst), 29);
  EXPECT_DOUBLE_EQ(brute_force(inst), 29);
}

TEST(RobotOptimum, AgreesWithBruteForceOnRandomInstances) {
  for (std::uint32_t seed = 1; seed <= 12; ++seed) {
    const auto inst = make_robot_instance({6, 3, 2, seed});
    const double expected = brute_force(inst);
    ASSERT_TRUE(std::isfinite(expected)) << "seed " << seed;
    EXPECT_NEAR(optimal_makespan(inst), expected, 1e-9) << "seed " << seed;
  }
}

TEST(RobotOptimum, RefusesMoreTasksThanItCanHold) {
  auto inst = line();
  for (int d = 0; d < 27; ++d)
    inst.goals.deliveries.push_back({std::string("m").append(std::to_string(d)), "p2", "p3"});
  EXPECT_THROW((void)optimal_makespan(inst), std::invalid_argument);
}

}  // namespace
}  // namespace mba::planner
