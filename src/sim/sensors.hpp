#pragma once

#include <numbers>
#include <random>
#include <vector>

#include "geometry/mission_time.hpp"
#include "geometry/pose.hpp"

namespace mba::sim {

class World;

struct LaserConfig {
  int beams = 181;
  double field_of_view = std::numbers::pi;  // rad, centred ahead
  double range_max = 8.0;                   // m
  double range_sigma = 0.01;                // m, Gaussian noise
  double dropout = 0.0;                     // probability a beam reads max range
  Pose2 mount;                              // on the robot
};

struct LaserReading {
  TimePoint stamp;
  double angle_min = 0.0;
  double angle_increment = 0.0;
  double range_max = 0.0;
  std::vector<double> ranges;
};

// A planar laser range finder ray-cast against the world.
class Laser {
 public:
  explicit Laser(LaserConfig config) : config_(config) {}
  [[nodiscard]] LaserReading scan(const World& world, const Pose2& robot, TimePoint t, std::mt19937_64& rng) const;
  [[nodiscard]] const LaserConfig& config() const { return config_; }

 private:
  LaserConfig config_;
};

struct OdometryConfig {
  double translation_sigma = 0.01;  // relative error per metre driven
  double rotation_sigma = 0.01;     // relative error per radian turned
  double rotation_per_metre = 0.0;  // rad/m of systematic drift
};

// Wheel odometry: the robot's motion as its encoders see it, with noise
// that grows with the motion, integrated from the start pose.
class Odometry {
 public:
  Odometry(Pose2 start, OdometryConfig config) : pose_(start), config_(config) {}
  void integrate(const Pose2& motion, std::mt19937_64& rng);
  [[nodiscard]] const Pose2& pose() const { return pose_; }

 private:
  Pose2 pose_;
  OdometryConfig config_;
};

struct BatteryConfig {
  double capacity_wh = 100.0;
  double idle_w = 5.0;       // electronics
  double motion_w = 20.0;    // extra, at full speed
  double charge_w = 60.0;    // at the dock
  double initial = 1.0;      // state of charge
  double dock_radius = 0.3;  // m: how close to the dock charges
};

// State of charge, drained by time and motion, charged at the dock while
// the robot stands still there.
class Battery {
 public:
  explicit Battery(BatteryConfig config) : config_(config), level_(config.initial) {}
  void step(double seconds, double speed_fraction, bool at_dock);
  [[nodiscard]] double level() const { return level_; }
  [[nodiscard]] bool charging() const { return charging_; }

 private:
  BatteryConfig config_;
  double level_;
  bool charging_ = false;
};

}  // namespace mba::sim
