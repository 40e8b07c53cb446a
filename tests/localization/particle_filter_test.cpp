#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "nav/particle_filter.hpp"
#include "office_drive.hpp"

namespace mba {
namespace {

nav::RangeScan to_range_scan(const sim::LaserReading& r) {
  return {r.angle_min, r.angle_increment, r.range_max, r.ranges};
}

struct DriveResult {
  double rms_position = 0.0;
  double rms_heading_deg = 0.0;
  double final_error = 0.0;
  double seconds = 0.0;
};

// Drives the office loop for `minutes`, localizing at 10 Hz, and measures
// the error of the estimate against the true pose from `measure_after_s`.
DriveResult drive_and_localize(nav::ParticleFilter& filter, sim::Simulator& sim, const nav::WaypointMap& wm,
                               const nav::CostMap& costs, double minutes, double measure_after_s,
                               std::optional<std::pair<double, Pose2>> kidnap = std::nullopt) {
  const std::vector<std::string> loop{"p1", "p4", "p2", "p4", "p8", "p6", "p7", "p3", "p4", "p5", "p1"};
  auto route = testing::route_through(wm, costs, loop);
  testing::RouteFollower follower{route};
  double sum_sq = 0.0;
  double sum_sq_heading = 0.0;
  int samples = 0;
  const TimePoint end = at_seconds(minutes * 60.0);
  TimePoint next_scan = sim.now();
  while (sim.now() < end) {
    if (!follower.drive(sim)) follower = testing::RouteFollower{route};
    sim.step();
    if (kidnap && to_seconds(sim.now()) >= kidnap->first) {
      // Carry the robot elsewhere: its odometry does not see it.
      sim.teleport(kidnap->second);
      route = testing::route_through(wm, costs, {"p7", "p3", "p4", "p2", "p5", "p1", "p4", "p8", "p6", "p7"});
      follower = testing::RouteFollower{route};
      kidnap.reset();
      continue;
    }
    if (sim.now() < next_scan) continue;
    next_scan = sim.now() + std::chrono::milliseconds(100);
    filter.update(sim.odometry(), to_range_scan(sim.scan()));
    const auto e = filter.estimate();
    const double d = distance(e.pose.position, sim.true_pose().position);
    if (std::getenv("MBA_DEBUG_LOCALIZATION") && static_cast<int>(to_seconds(sim.now()) * 10) % 100 == 0) {
      std::fprintf(stderr, "t=%.0f error %.2f m, %zu particles\n", to_seconds(sim.now()), d, filter.particles().size());
    }
    if (to_seconds(sim.now()) < measure_after_s) continue;
    const double h = rad_to_deg(angle_difference(e.pose.theta, sim.true_pose().theta));
    sum_sq += d * d;
    sum_sq_heading += h * h;
    ++samples;
  }
  DriveResult r;
  r.rms_position = std::sqrt(sum_sq / samples);
  r.rms_heading_deg = std::sqrt(sum_sq_heading / samples);
  r.final_error = distance(filter.estimate().pose.position, sim.true_pose().position);
  r.seconds = to_seconds(sim.now());
  return r;
}

sim::SimulatorConfig noisy_config(std::uint64_t seed) {
  sim::SimulatorConfig c;
  c.seed = seed;
  c.laser.beams = 181;
  c.laser.range_sigma = 0.02;
  c.laser.dropout = 0.02;
  c.odometry.translation_sigma = 0.05;
  c.odometry.rotation_sigma = 0.05;
  c.odometry.rotation_per_metre = 0.01;
  return c;
}

nav::LocalizerOptions tracking_options() {
  nav::LocalizerOptions o;
  o.particles = 300;
  o.laser.beams = 40;
  return o;
}

TEST(ParticleFilter, TracksATenMinuteNoisyDriveThroughTheOffice) {
  const nav::WaypointMap wm = nav::load_waypoints(testing::office_waypoints());
  const nav::CostMap costs{wm.map.grid, {.robot_radius = 0.35}};
  const Pose2 start{wm.at("p1").position, 0.3};
  sim::Simulator sim{sim::World{wm.map.grid}, noisy_config(7), start};
  nav::ParticleFilter filter{wm.map.grid, tracking_options(), 11};
  // Started 0.4 m and 10 degrees off the true pose.
  filter.initialize({start.position + Vec2{0.3, -0.26}, start.theta + deg_to_rad(10)}, 0.3, 0.3, deg_to_rad(10));
  const DriveResult r = drive_and_localize(filter, sim, wm, costs, 10.0, 0.0);
  EXPECT_GE(r.seconds, 600.0);
  std::fprintf(stderr, "tracking: RMS %.3f m, %.2f deg\n", r.rms_position, r.rms_heading_deg);
  EXPECT_LT(r.rms_position, 0.10) << "RMS position error, metres";
  EXPECT_LT(r.rms_heading_deg, 3.0) << "RMS heading error, degrees";
}

TEST(ParticleFilter, RecoversFromAKidnappingInGlobalMode) {
  const nav::WaypointMap wm = nav::load_waypoints(testing::office_waypoints());
  const nav::CostMap costs{wm.map.grid, {.robot_radius = 0.35}};
  const Pose2 start{wm.at("p1").position, 0.3};
  sim::Simulator sim{sim::World{wm.map.grid}, noisy_config(3), start};
  nav::LocalizerOptions options = tracking_options();
  options.particles = 2000;
  options.kld = true;
  options.min_particles = 500;
  options.max_particles = 20000;
  options.recover = true;
  options.laser.beams = 90;  // the office's rooms look alike: global localization needs the detail
  nav::ParticleFilter filter{wm.map.grid, options, 4};
  filter.initialize_global();
  // Localize globally, then carry the robot from the west end to office S6.
  const DriveResult r =
      drive_and_localize(filter, sim, wm, costs, 6.0, 300.0, std::pair{120.0, Pose2{wm.at("p7").position, 1.5}});
  std::fprintf(stderr, "kidnap: final error %.3f m, RMS %.3f m\n", r.final_error, r.rms_position);
  EXPECT_LT(r.final_error, 0.3) << "metres from the true pose at the end";
  EXPECT_LT(r.rms_position, 0.3) << "RMS over the last minute";
}

TEST(ParticleFilter, EstimateIsTheWeightedMeanWithItsSpread) {
  nav::OccupancyGrid grid{100, 100, 0.1};
  nav::LocalizerOptions o;
  o.particles = 4000;
  nav::ParticleFilter filter{grid, o, 1};
  filter.initialize({{5.0, 5.0}, 3.1}, 0.2, 0.1, 0.05);
  const auto e = filter.estimate();
  EXPECT_NEAR(e.pose.position.x, 5.0, 0.02);
  EXPECT_NEAR(e.pose.position.y, 5.0, 0.01);
  EXPECT_NEAR(std::abs(e.pose.theta), 3.1, 0.01) << "circular mean across the +-pi seam";
  EXPECT_NEAR(e.covariance[0], 0.04, 0.004);
  EXPECT_NEAR(e.covariance[4], 0.01, 0.001);
  EXPECT_NEAR(e.covariance[8], 0.0025, 0.0003);
}

TEST(ParticleFilter, WaitsUntilTheRobotHasMoved) {
  nav::OccupancyGrid grid{100, 100, 0.1};
  nav::ParticleFilter filter{grid, {}, 1};
  filter.initialize({{5.0, 5.0}, 0.0}, 0.1, 0.1, 0.1);
  const nav::RangeScan scan{-1.0, 1.0, 8.0, {8.0, 8.0, 8.0}};
  EXPECT_TRUE(filter.update({}, scan)) << "the first scan counts";
  EXPECT_FALSE(filter.update({{0.01, 0.0}, 0.0}, scan));
  EXPECT_FALSE(filter.update({{0.04, 0.0}, 0.0}, scan));
  EXPECT_TRUE(filter.update({{0.06, 0.0}, 0.0}, scan)) << "5 cm since the last update, by steps";
}

TEST(ParticleFilter, IsDeterministicForASeed) {
  const nav::WaypointMap wm = nav::load_waypoints(testing::office_waypoints());
  const auto run = [&](std::uint64_t seed) {
    nav::ParticleFilter filter{wm.map.grid, tracking_options(), seed};
    filter.initialize_global();
    sim::Simulator sim{sim::World{wm.map.grid}, noisy_config(1), {wm.at("p4").position, 0.0}};
    sim.command(0.4, 0.1);
    for (int i = 0; i < 20; ++i) {
      sim.run_until(sim.now() + std::chrono::milliseconds(100));
      filter.update(sim.odometry(), to_range_scan(sim.scan()));
    }
    return filter.estimate().pose;
  };
  EXPECT_EQ(run(42), run(42));
  EXPECT_NE(run(42), run(43));
}

}  // namespace
}  // namespace mba
