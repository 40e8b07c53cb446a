#pragma once

// A deliberately small world for `mba demo`: a point robot in an empty
// rectangular room, three behaviors and three motivations written against
// the core's plug-in interfaces. It shows the core at work before the real
// simulator, behaviors and motivations exist, and doubles as the smallest
// example of extending MBA (docs/EXTENDING.md).

#include <vector>

#include "core/behavior.hpp"
#include "core/motivation.hpp"
#include "core/task_types.hpp"

namespace mba::demo {

struct Room {
  double width = 12.0;
  double height = 4.0;
};

// Unicycle kinematics inside the room; walls stop it.
class PointRobot {
 public:
  explicit PointRobot(Pose2 start) : pose_(start) {}
  void step(MotorCommand command, Duration dt, const Room& room);
  [[nodiscard]] Percepts sense(const Room& room, TimePoint now) const;
  [[nodiscard]] const Pose2& pose() const { return pose_; }
  [[nodiscard]] double distance() const { return distance_; }

 private:
  Pose2 pose_;
  double distance_ = 0.0;
  MotorCommand velocity_;
};

void register_task_types(TaskTypeRegistry& types);
void register_behaviors(BehaviorRegistry& behaviors);
void register_motivations(MotivationRegistry& motivations);

// When the demo's user asks for the robot to go where.
struct Request {
  TimePoint at;
  Vec2 target;
};
[[nodiscard]] std::vector<Request> demo_requests();

}  // namespace mba::demo
