#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/simulator.hpp"

namespace mba::sim {
namespace {

constexpr double pi = std::numbers::pi;

// A 10 m x 6 m room at 5 cm: walls one cell thick around the edge.
nav::OccupancyGrid room() {
  nav::OccupancyGrid grid{200, 120, 0.05};
  for (int x = 0; x < 200; ++x) {
    grid.set({x, 0}, nav::OccupancyGrid::kOccupied);
    grid.set({x, 119}, nav::OccupancyGrid::kOccupied);
  }
  for (int y = 0; y < 120; ++y) {
    grid.set({0, y}, nav::OccupancyGrid::kOccupied);
    grid.set({199, y}, nav::OccupancyGrid::kOccupied);
  }
  return grid;
}

SimulatorConfig exact() {
  SimulatorConfig c;
  c.laser.range_sigma = 0.0;
  c.laser.dropout = 0.0;
  c.odometry = {0.0, 0.0, 0.0};
  return c;
}

TEST(Laser, RangesAreExactOnASyntheticMap) {
  Simulator sim{World{room()}, exact(), {{3.0, 2.0}, 0.0}};
  const LaserReading scan = sim.scan();
  ASSERT_EQ(scan.ranges.size(), 181U);
  EXPECT_DOUBLE_EQ(scan.angle_min, -pi / 2);
  // Walls' inner faces: x = 9.95 ahead, y = 0.05 to the right, y = 5.95 to the left.
  EXPECT_NEAR(scan.ranges[90], 6.95, 1e-9);
  EXPECT_NEAR(scan.ranges[0], 1.95, 1e-9);
  EXPECT_NEAR(scan.ranges[180], 3.95, 1e-9);
  // 45 degrees to the left: hits y = 5.95 at 3.95 * sqrt(2).
  EXPECT_NEAR(scan.ranges[135], 3.95 * std::numbers::sqrt2, 1e-9);
}

TEST(Laser, ReportsMaxRangeBeyondItsReach) {
  SimulatorConfig c = exact();
  c.laser.range_max = 4.0;
  Simulator sim{World{room()}, c, {{3.0, 2.0}, 0.0}};
  const LaserReading scan = sim.scan();
  EXPECT_DOUBLE_EQ(scan.ranges[90], 4.0);
  EXPECT_NEAR(scan.ranges[0], 1.95, 1e-9);
}

TEST(Laser, NoiseStaysWithinItsBoundsAndDropoutsReadMaxRange) {
  SimulatorConfig c = exact();
  c.laser.range_sigma = 0.02;
  c.laser.dropout = 0.1;
  Simulator sim{World{room()}, c, {{3.0, 2.0}, 0.0}};
  int dropped = 0;
  int total = 0;
  double sum = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double r = sim.scan().ranges[90];
    ++total;
    if (r == c.laser.range_max) {
      ++dropped;
      continue;
    }
    EXPECT_LT(std::abs(r - 6.95), 5 * 0.02);
    sum += r;
  }
  EXPECT_NEAR(static_cast<double>(dropped) / total, 0.1, 0.06);
  EXPECT_NEAR(sum / (total - dropped), 6.95, 0.01);
}

TEST(Laser, SeesPeopleAndClosedDoors) {
  Person standing{{{{6.0, 2.0}, 0.0}}, 1.0, {}, 0.25, false};
  Door door{{4.0, 0.0}, {4.0, 6.0}, false, {at_seconds(1.0)}};
  Simulator sim{World{room(), {standing}, {door}}, exact(), {{3.0, 2.0}, 0.0}};
  EXPECT_NEAR(sim.scan().ranges[90], 2.75, 1e-9) << "the person, 3 m ahead, 0.25 m radius";
  sim.run_until(at_seconds(1.0));
  EXPECT_NEAR(sim.scan().ranges[90], 1.0, 1e-9) << "the door, now closed";
}

TEST(Robot, NeverPassesThroughAWall) {
  Simulator sim{World{room()}, exact(), {{8.0, 3.0}, 0.0}};
  sim.command(0.5, 0.0);
  bool bumped = false;
  for (int i = 0; i < 1500; ++i) {
    sim.step();
    bumped = bumped || sim.bumper();
    ASSERT_GE(sim.world().clearance(sim.true_pose().position, sim.config().robot.radius, sim.now()), -1e-9);
  }
  EXPECT_TRUE(bumped);
  EXPECT_EQ(sim.robot().collisions(), 1);
  EXPECT_LT(sim.true_pose().position.x, 9.95 - 0.25 + 1e-9);
  EXPECT_GT(sim.true_pose().position.x, 9.95 - 0.25 - 0.05);
}

TEST(Robot, NeverPassesThroughAClosedDoorAndPassesOnceItOpens) {
  Door door{{5.0, 0.0}, {5.0, 6.0}, true, {at_seconds(20.0)}};
  Simulator sim{World{room(), {}, {door}}, exact(), {{3.0, 3.0}, 0.0}};
  sim.command(0.5, 0.0);
  sim.run_until(at_seconds(19.0));
  EXPECT_LT(sim.true_pose().position.x, 5.0 - 0.25 + 1e-9);
  EXPECT_GE(sim.robot().collisions(), 1);
  sim.run_until(at_seconds(25.0));
  EXPECT_GT(sim.true_pose().position.x, 5.5);
}

TEST(Robot, StopsForAPersonInTheWay) {
  Person blocking{{{{6.0, 3.0}, 0.0}}, 1.0, {}, 0.3, false};
  Simulator sim{World{room(), {blocking}}, exact(), {{3.0, 3.0}, 0.0}};
  sim.command(0.5, 0.0);
  sim.run_until(at_seconds(15.0));
  EXPECT_NEAR(sim.true_pose().position.x, 6.0 - 0.3 - 0.25, 0.05);
  EXPECT_TRUE(sim.bumper());
}

TEST(Robot, RespectsSpeedAndAccelerationLimits) {
  Simulator sim{World{room()}, exact(), {{1.0, 3.0}, 0.0}};
  sim.command(5.0, 0.0);
  sim.step();
  EXPECT_NEAR(sim.robot().linear(), 0.8 * 0.02, 1e-12);
  sim.run_until(at_seconds(2.0));
  EXPECT_DOUBLE_EQ(sim.robot().linear(), 0.5);
  EXPECT_NEAR(sim.robot().distance_travelled(), 0.5 * 2.0 - 0.5 * 0.5 / (2 * 0.8), 0.02);
}

TEST(Robot, DrivesExactArcs) {
  Simulator sim{World{room()}, exact(), {{5.0, 3.0}, 0.0}};
  SimulatorConfig c = exact();
  c.robot.linear_acceleration = 1e9;
  c.robot.angular_acceleration = 1e9;
  Simulator arc{World{room()}, c, {{5.0, 2.0}, 0.0}};
  arc.command(0.5, 0.5);  // a 1 m radius circle
  arc.run_until(at_seconds(2 * pi / 0.5));
  EXPECT_NEAR(arc.true_pose().position.x, 5.0, 0.02);
  EXPECT_NEAR(arc.true_pose().position.y, 2.0, 0.02);
}

TEST(People, WalkTheirRoutesAndStandWhereTold) {
  const Person p{{{{0.0, 0.0}, 2.0}, {{4.0, 0.0}, 0.0}}, 1.0, at_seconds(10.0), 0.25, false};
  EXPECT_EQ(p.position_at(at_seconds(5.0)), (Vec2{0.0, 0.0}));
  EXPECT_EQ(p.position_at(at_seconds(11.0)), (Vec2{0.0, 0.0}));  // standing 2 s
  EXPECT_EQ(p.position_at(at_seconds(13.0)), (Vec2{1.0, 0.0}));
  EXPECT_EQ(p.position_at(at_seconds(100.0)), (Vec2{4.0, 0.0}));
  Person loop = p;
  loop.loop = true;
  EXPECT_EQ(loop.position_at(at_seconds(10.0 + 2.0 + 4.0 + 2.0)), (Vec2{2.0, 0.0}));  // on the way back
  EXPECT_EQ(loop.position_at(at_seconds(10.0 + 10.0 + 3.0)), (Vec2{1.0, 0.0}));       // second lap
}

TEST(Doors, OpenAndCloseAtTheirTimes) {
  const Door d{{0, 0}, {1, 0}, false, {at_seconds(5), at_seconds(8)}};
  EXPECT_FALSE(d.closed_at(at_seconds(4.9)));
  EXPECT_TRUE(d.closed_at(at_seconds(5)));
  EXPECT_FALSE(d.closed_at(at_seconds(8)));
}

TEST(Odometry, IsExactWithoutNoiseAndDriftsWithIt) {
  SimulatorConfig noisy = exact();
  noisy.odometry = {0.05, 0.05, 0.02};
  Simulator clean{World{room()}, exact(), {{2.0, 3.0}, 0.0}};
  Simulator drifting{World{room()}, noisy, {{2.0, 3.0}, 0.0}};
  for (Simulator* s : {&clean, &drifting}) {
    s->command(0.4, 0.2);
    s->run_until(at_seconds(20.0));
  }
  EXPECT_NEAR(distance(clean.odometry().position, clean.true_pose().position), 0.0, 1e-9);
  EXPECT_GT(distance(drifting.odometry().position, drifting.true_pose().position), 0.01);
}

TEST(Battery, DrainsWithTimeAndMotionAndChargesAtTheDock) {
  SimulatorConfig c = exact();
  c.battery = {100.0, 10.0, 20.0, 50.0, 0.5, 0.3};
  c.dock = {{2.0, 3.0}, 0.0};
  Simulator sim{World{room()}, c, {{5.0, 3.0}, 0.0}};
  sim.run_until(at_seconds(360.0));  // 10 W for 0.1 h = 1 Wh of 100
  EXPECT_NEAR(sim.battery(), 0.49, 1e-9);
  Simulator docked{World{room()}, c, c.dock};
  docked.run_until(at_seconds(360.0));  // charging at 50 W
  EXPECT_NEAR(docked.battery(), 0.55, 1e-9);
  EXPECT_TRUE(docked.charging());
  Simulator moving{World{room()}, c, {{1.0, 3.0}, 0.0}};
  moving.command(0.5, 0.0);
  moving.run_until(at_seconds(10.0));
  EXPECT_LT(moving.battery(), 0.5 - 10.0 * 10.0 / 3600.0 / 100.0);
}

TEST(Simulator, IsDeterministicForASeed) {
  const auto run = [](std::uint64_t seed) {
    SimulatorConfig c;
    c.seed = seed;
    c.laser.dropout = 0.05;
    Person walker{{{{2.0, 1.0}, 1.0}, {{8.0, 5.0}, 0.0}}, 0.8, at_seconds(1.0), 0.25, true};
    Simulator sim{World{room(), {walker}}, c, {{2.0, 3.0}, 0.0}};
    std::vector<double> trace;
    for (int i = 0; i < 300; ++i) {
      sim.command(0.4, std::sin(i * 0.05));
      sim.step();
      if (i % 10 == 0) {
        const auto scan = sim.scan();
        trace.insert(trace.end(), scan.ranges.begin(), scan.ranges.end());
      }
    }
    trace.push_back(sim.odometry().position.x);
    trace.push_back(sim.true_pose().position.y);
    return trace;
  };
  EXPECT_EQ(run(9), run(9));
  EXPECT_NE(run(9), run(10));
}

}  // namespace
}  // namespace mba::sim
