#pragma once

#include "geometry/mission_time.hpp"
#include "geometry/pose.hpp"

namespace mba::sim {

class World;

struct RobotLimits {
  double radius = 0.25;               // m
  double max_linear = 0.5;            // m/s, forwards and backwards
  double max_angular = 1.5;           // rad/s
  double linear_acceleration = 0.8;   // m/s^2
  double angular_acceleration = 3.0;  // rad/s^2
};

// A differential-drive base: velocity commands limited in speed and
// acceleration, moved in exact arcs. It never passes through anything: a
// step that would bring it into contact is not taken; it stops and its
// bumper fires.
class DiffDriveRobot {
 public:
  DiffDriveRobot(Pose2 start, RobotLimits limits);

  void command(double linear, double angular);
  // Puts the robot at `pose`, at rest, as if carried there.
  void teleport(const Pose2& pose);
  // Moves by one step of `dt` at time `t` (the world as it is then).
  void step(const World& world, Duration dt, TimePoint t);

  [[nodiscard]] const Pose2& pose() const { return pose_; }
  [[nodiscard]] double linear() const { return linear_; }
  [[nodiscard]] double angular() const { return angular_; }
  [[nodiscard]] const RobotLimits& limits() const { return limits_; }
  // The motion of the last step, in the robot's frame at its start.
  [[nodiscard]] const Pose2& last_motion() const { return last_motion_; }
  // Whether the last step was stopped by contact.
  [[nodiscard]] bool bumped() const { return bumped_; }
  [[nodiscard]] int collisions() const { return collisions_; }
  [[nodiscard]] double distance_travelled() const { return travelled_; }

 private:
  Pose2 pose_;
  RobotLimits limits_;
  double target_linear_ = 0.0;
  double target_angular_ = 0.0;
  double linear_ = 0.0;
  double angular_ = 0.0;
  Pose2 last_motion_;
  bool bumped_ = false;
  bool in_contact_ = false;
  int collisions_ = 0;
  double travelled_ = 0.0;
};

}  // namespace mba::sim
