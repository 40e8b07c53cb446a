#pragma once

#include <array>
#include <optional>
#include <vector>

#include "geometry/mission_time.hpp"
#include "geometry/pose.hpp"

namespace mba {

// One sweep of a planar range finder. Beam i points at
// angle_min + i * angle_increment in the robot's frame.
struct LaserScan {
  TimePoint stamp;
  double angle_min = 0.0;
  double angle_increment = 0.0;
  double range_max = 0.0;
  std::vector<double> ranges;  // metres; range_max where nothing was hit

  [[nodiscard]] double angle_of(std::size_t beam) const {
    return angle_min + static_cast<double>(beam) * angle_increment;
  }
};

// A velocity of a differential-drive base: commanded, or measured.
struct MotorCommand {
  double linear = 0.0;   // m/s
  double angular = 0.0;  // rad/s
  friend bool operator==(const MotorCommand&, const MotorCommand&) = default;
};

struct PoseEstimate {
  Pose2 pose;
  std::array<double, 9> covariance{};  // row-major over (x, y, theta)
};

// What the robot senses, as motivations and behaviors see it. The same type
// whether it comes from the simulator or from a real robot's drivers.
struct Percepts {
  TimePoint stamp;
  Pose2 odometry;
  MotorCommand velocity;                     // measured by odometry
  std::optional<PoseEstimate> localization;  // set while Localize is active
  std::optional<LaserScan> laser;
  double battery = 1.0;  // state of charge in [0, 1]
  bool bumper = false;
  bool docked = false;

  // The pose other modules should use: the localizer's when it runs, else odometry.
  [[nodiscard]] const Pose2& pose() const { return localization ? localization->pose : odometry; }
};

}  // namespace mba
