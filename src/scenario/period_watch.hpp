#pragma once

#include <map>
#include <optional>

#include "core/task_workspace.hpp"
#include "geometry/vec2.hpp"
#include "motivations/world_model.hpp"

namespace mba {

// Watches the robot during the period of each task that has one (a
// Guard): it is on time when the robot is at its place from the period's
// start to its end.
class PeriodWatch {
 public:
  PeriodWatch(const TaskWorkspace& workspace, const WorldModel& world) : workspace_(workspace), world_(world) {}

  void check(TimePoint now, Vec2 robot);
  [[nodiscard]] bool on_time(TaskId task) const;

 private:
  const TaskWorkspace& workspace_;
  const WorldModel& world_;
  std::map<TaskId, std::optional<bool>> verdicts_;
};

}  // namespace mba
