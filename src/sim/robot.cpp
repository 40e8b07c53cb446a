#include "sim/robot.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/angle.hpp"
#include "sim/world.hpp"

namespace mba::sim {

namespace {

constexpr double kSeparation = 0.1;  // metres, more than a map cell: clearance comes in cell steps

double approach(double current, double target, double max_change) {
  return current + std::clamp(target - current, -max_change, max_change);
}

// The displacement of moving at (v, w) for s seconds, in the starting frame.
Pose2 arc(double v, double w, double s) {
  if (std::abs(w) < 1e-9) return {{v * s, 0.0}, 0.0};
  const double r = v / w;
  const double dtheta = w * s;
  return {{r * std::sin(dtheta), r * (1.0 - std::cos(dtheta))}, dtheta};
}

}  // namespace

DiffDriveRobot::DiffDriveRobot(Pose2 start, RobotLimits limits) : pose_(start), limits_(limits) {}

void DiffDriveRobot::teleport(const Pose2& pose) {
  pose_ = pose;
  linear_ = angular_ = target_linear_ = target_angular_ = 0.0;
  last_motion_ = {};
  in_contact_ = false;
}

void DiffDriveRobot::command(double linear, double angular) {
  target_linear_ = std::clamp(linear, -limits_.max_linear, limits_.max_linear);
  target_angular_ = std::clamp(angular, -limits_.max_angular, limits_.max_angular);
}

void DiffDriveRobot::step(const World& world, Duration dt, TimePoint t) {
  const double s = to_seconds(dt);
  linear_ = approach(linear_, target_linear_, limits_.linear_acceleration * s);
  angular_ = approach(angular_, target_angular_, limits_.angular_acceleration * s);
  const Pose2 motion = arc(linear_, angular_, s);
  const Pose2 next = pose_.compose(motion);

  // Check the way, not only the end, at a quarter of the radius: no step
  // may hop over a thin wall or a person. Moving away from a contact is
  // allowed; moving deeper into one is not.
  const double start_clearance = world.clearance(pose_.position, limits_.radius, t);
  const double length = motion.position.norm();
  const int samples = std::max(1, static_cast<int>(std::ceil(length / (limits_.radius / 4.0))));
  bool blocked = false;
  for (int i = 1; i <= samples && !blocked; ++i) {
    const Vec2 p = pose_.position + (next.position - pose_.position) * (static_cast<double>(i) / samples);
    const double c = world.clearance(p, limits_.radius, t);
    blocked = c < 0.0 && c < start_clearance;
  }
  bumped_ = blocked;
  if (blocked) {
    if (!in_contact_) ++collisions_;
    in_contact_ = true;
    linear_ = 0.0;
    last_motion_ = {{0.0, 0.0}, motion.theta};
    pose_.theta = normalize_angle(pose_.theta + motion.theta);  // turning in place is always possible
    return;
  }
  // A new collision counts only once the robot has come clear of the last:
  // creeping along a wall is one contact, not one per step.
  if (world.clearance(next.position, limits_.radius, t) > kSeparation) in_contact_ = false;
  last_motion_ = motion;
  travelled_ += length;
  pose_ = next;
}

}  // namespace mba::sim
