#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "behaviors/avoid.hpp"
#include "behaviors/goto_point.hpp"
#include "behaviors/localize.hpp"
#include "behaviors/simple_behaviors.hpp"
#include "behaviors/standard_behaviors.hpp"
#include "behaviors/wander.hpp"

namespace mba::behaviors {
namespace {

// A scan of 181 beams over 180 degrees, everything at `range` except a wall
// `ahead` metres in front (x = ahead for |y| small).
LaserScan scan_with_wall_ahead(double ahead, double range = 8.0) {
  LaserScan s;
  s.angle_min = -std::numbers::pi / 2;
  s.angle_increment = std::numbers::pi / 180;
  s.range_max = 8.0;
  for (int i = 0; i < 181; ++i) {
    const double a = s.angle_min + i * s.angle_increment;
    s.ranges.push_back(std::cos(a) > 0.1 ? std::min(range, ahead / std::cos(a)) : range);
  }
  return s;
}

Percepts moving(LaserScan scan, double speed = 0.4) {
  Percepts p;
  p.laser = std::move(scan);
  p.velocity = {speed, 0.0};
  return p;
}

TEST(Avoid, StaysQuietWhenTheWayIsClear) {
  Settings defaults{"Avoid", {}};
  Avoid avoid{defaults};
  EXPECT_FALSE(avoid.compute(moving(scan_with_wall_ahead(3.0)), {}).command);
}

TEST(Avoid, SlowsNearAnObstacleAndStopsBeforeContact) {
  Settings defaults{"Avoid", {}};
  Avoid avoid{defaults};
  const auto slow = avoid.compute(moving(scan_with_wall_ahead(0.6)), {}).command;
  ASSERT_TRUE(slow);
  EXPECT_GT(slow->linear, 0.0);
  EXPECT_LT(slow->linear, 0.5);
  EXPECT_NE(slow->angular, 0.0) << "turns away";
  const auto stop = avoid.compute(moving(scan_with_wall_ahead(0.28)), {}).command;
  ASSERT_TRUE(stop);
  EXPECT_DOUBLE_EQ(stop->linear, 0.0);
}

TEST(Avoid, TurnsAwayFromTheObstaclesSide) {
  Settings defaults{"Avoid", {}};
  Avoid avoid{defaults};
  LaserScan s = scan_with_wall_ahead(8.0);
  s.ranges[100] = 0.5;  // 10 degrees to the left, 0.49 m ahead
  const auto c = avoid.compute(moving(s), {}).command;
  ASSERT_TRUE(c);
  EXPECT_LT(c->angular, 0.0) << "obstacle on the left: turn right";
}

TEST(Goto, DrivesToItsTargetAndSucceedsThere) {
  Settings defaults{"GotoPoint", {}};
  GotoPoint go{defaults};
  go.activate({{"target", Vec2{2.0, 0.0}}});
  Percepts p;
  const auto out = go.compute(p, {});
  ASSERT_TRUE(out.command);
  EXPECT_GT(out.command->linear, 0.3);
  EXPECT_NEAR(out.command->angular, 0.0, 1e-9);
  EXPECT_EQ(out.result.state, BehaviorState::Running);
  p.odometry = {{1.0, 0.0}, 0.0};
  EXPECT_NEAR(go.compute(p, at_seconds(1)).result.progress, 0.5, 1e-9);
  p.odometry = {{1.9, 0.0}, 0.0};
  EXPECT_EQ(go.compute(p, at_seconds(2)).result.state, BehaviorState::Succeeded);
}

TEST(Goto, TurnsInPlaceTowardsATargetBehind) {
  Settings defaults{"GotoPoint", {}};
  GotoPoint go{defaults};
  go.activate({{"target", Vec2{-2.0, 0.1}}});
  const auto out = go.compute(Percepts{}, {});
  EXPECT_DOUBLE_EQ(out.command->linear, 0.0);
  EXPECT_GT(std::abs(out.command->angular), 1.0);
}

TEST(Goto, FailsWhenItMakesNoHeadway) {
  Settings quick{"Goto", {{"stuck_seconds", 5.0}}};
  GotoPoint go{quick};
  go.activate({{"target", Vec2{5.0, 0.0}}});
  Percepts stuck;
  EXPECT_EQ(go.compute(stuck, at_seconds(0)).result.state, BehaviorState::Running);
  EXPECT_EQ(go.compute(stuck, at_seconds(4)).result.state, BehaviorState::Running);
  const auto out = go.compute(stuck, at_seconds(6));
  EXPECT_EQ(out.result.state, BehaviorState::Failed);
  EXPECT_FALSE(out.result.detail.empty());
}

TEST(Goto, KeepsOffWhatItSeesBeside) {
  Settings defaults{"GotoPoint", {}};
  GotoPoint go{defaults};
  go.activate({{"target", Vec2{5.0, 0.0}}});
  Percepts p;
  LaserScan s = scan_with_wall_ahead(8.0);
  for (int i = 130; i < 170; ++i) s.ranges[static_cast<std::size_t>(i)] = 0.35;  // something close on the left
  p.laser = s;
  EXPECT_LT(go.compute(p, {}).command->angular, 0.0) << "bends right, away from it";
}

TEST(RestAndMove, StopAndGoStraight) {
  Rest rest;
  EXPECT_EQ(rest.compute({}, {}).command, (MotorCommand{0.0, 0.0}));
  Settings slow{"Move", {{"speed", 0.2}}};
  Move move{slow};
  EXPECT_EQ(move.compute({}, {}).command, (MotorCommand{0.2, 0.0}));
}

TEST(Wander, IsDeterministicForItsSeedAndTurnsFromWalls) {
  const auto commands = [](std::uint64_t seed) {
    Settings seeded{"Wander", {{"seed", seed}}};
    Wander w{seeded};
    std::vector<double> turns;
    for (int t = 0; t < 40; ++t)
      turns.push_back(w.compute(moving(scan_with_wall_ahead(8.0)), at_seconds(t)).command->angular);
    return turns;
  };
  EXPECT_EQ(commands(3), commands(3));
  EXPECT_NE(commands(3), commands(4));
  Settings defaults{"Wander", {}};
  Wander w{defaults};
  const auto near_wall = w.compute(moving(scan_with_wall_ahead(0.5)), {}).command;
  EXPECT_LT(near_wall->linear, 0.3);
}

TEST(Localize, GivesAnEstimateAndNoCommand) {
  nav::OccupancyGrid grid{100, 100, 0.1};
  for (int i = 0; i < 100; ++i) {
    grid.set({i, 0}, nav::OccupancyGrid::kOccupied);
    grid.set({0, i}, nav::OccupancyGrid::kOccupied);
  }
  Settings defaults{"Localize", {}};
  Localize localize{grid, defaults};
  localize.activate({});
  Percepts p;
  p.odometry = {{5.0, 5.0}, 0.0};
  const auto out = localize.compute(p, {});
  EXPECT_FALSE(out.command);
  ASSERT_TRUE(out.pose_estimate);
  EXPECT_NEAR(out.pose_estimate->pose.position.x, 5.0, 0.1);
  EXPECT_GT(out.pose_estimate->covariance[0], 0.0);
}

TEST(StandardBehaviors, AreRegisteredByName) {
  nav::OccupancyGrid grid{10, 10, 0.1};
  BehaviorRegistry registry;
  register_standard_behaviors(registry, grid);
  for (const char* name : {"Move", "Rest", "Goto", "Avoid", "Wander", "Localize"}) {
    EXPECT_NE(registry.create(name), nullptr) << name;
  }
  EXPECT_EQ(default_subsumption_order().front(), "Avoid");
}

}  // namespace
}  // namespace mba::behaviors
