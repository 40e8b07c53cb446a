#pragma once

#include <cstdint>
#include <random>

#include "sim/robot.hpp"
#include "sim/sensors.hpp"
#include "sim/world.hpp"

namespace mba::sim {

struct SimulatorConfig {
  Duration step = std::chrono::milliseconds(20);
  RobotLimits robot;
  LaserConfig laser;
  OdometryConfig odometry;
  BatteryConfig battery;
  Pose2 dock;
  std::uint64_t seed = 1;
};

// The 2D simulator: fixed steps, deterministic for a seed, as fast as the
// CPU allows (pacing to real time is the caller's business). It knows
// nothing of what drives the robot: commands in, readings out.
class Simulator {
 public:
  Simulator(World world, SimulatorConfig config, Pose2 start);

  void command(double linear, double angular) { robot_.command(linear, angular); }
  // One fixed step: the robot moves, odometry and battery follow. A flat
  // battery stops the motors.
  void step();
  // Steps until at least `until`.
  void run_until(TimePoint until);
  // Carries the robot elsewhere without its odometry noticing: the
  // "kidnapped robot" of localization tests.
  void teleport(const Pose2& pose) { robot_.teleport(pose); }

  [[nodiscard]] LaserReading scan();
  [[nodiscard]] const Pose2& odometry() const { return odometry_.pose(); }
  [[nodiscard]] double battery() const { return battery_.level(); }
  [[nodiscard]] bool charging() const { return battery_.charging(); }
  [[nodiscard]] bool bumper() const { return robot_.bumped(); }

  [[nodiscard]] TimePoint now() const { return now_; }
  [[nodiscard]] const Pose2& true_pose() const { return robot_.pose(); }
  [[nodiscard]] const DiffDriveRobot& robot() const { return robot_; }
  [[nodiscard]] const World& world() const { return world_; }
  [[nodiscard]] const SimulatorConfig& config() const { return config_; }

 private:
  World world_;
  SimulatorConfig config_;
  DiffDriveRobot robot_;
  Laser laser_;
  Odometry odometry_;
  Battery battery_;
  std::mt19937_64 rng_;
  TimePoint now_;
};

}  // namespace mba::sim
