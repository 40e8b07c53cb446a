#pragma once

#include <optional>

#include "core/task_workspace.hpp"
#include "geometry/vec2.hpp"
#include "motivations/world_model.hpp"

namespace mba {

// Measures how long the robot stood still while it had somewhere to be: the
// longest continuous time it stayed within a small disc while at least one
// high-level task (Guard, Deliver-Message, Recharge) was open and the robot
// was at none of the places the open tasks need (each one's next location;
// a Guard's area at any time, since waiting there for its start is work).
// A robot that freezes with work to do shows up here; one that waits at a
// Guard's area, gets a message or charges at the dock does not.
//
// Checked once a second with the true pose. "Still" is staying within
// `radius` of where the stand began, so that a robot turning on the spot or
// jostled by Avoid still counts as standing, and one creeping away does not.
class StandstillWatch {
 public:
  StandstillWatch(const TaskWorkspace& workspace, const WorldModel& world, double radius = 0.25);

  void check(TimePoint now, Vec2 robot);

  // The longest stand so far (zero when there was none), and when it began.
  [[nodiscard]] Duration longest() const { return longest_; }
  [[nodiscard]] std::optional<TimePoint> longest_began() const { return longest_began_; }

 private:
  // Whether the robot has work to do and is not at any place it needs.
  [[nodiscard]] bool idle_with_work(Vec2 robot) const;

  const TaskWorkspace& workspace_;
  const WorldModel& world_;
  double radius_;
  std::optional<TimePoint> since_;  // the current stand's beginning
  Vec2 anchor_;                     // and where it began
  Duration longest_{};
  std::optional<TimePoint> longest_began_;
};

}  // namespace mba
