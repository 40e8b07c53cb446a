#pragma once

#include <optional>
#include <string>

#include "application/application.hpp"
#include "core/task.hpp"

namespace mba::app {

// The stage of its recipe a task is at: the one its `stage` parameter
// names, else the first.
[[nodiscard]] const Stage* current_stage(const TaskType& type, const Task& task);
// Its position in the recipe (0 for the first).
[[nodiscard]] std::size_t stage_index(const TaskType& type, const Stage& stage);
// Where the stage takes the robot: the waypoint its parameter names.
[[nodiscard]] std::optional<std::string> place_of(const Stage& stage, const Task& task);
// When the stay at the task's current stage may begin and when it must be
// over: its period for a stay through the period, else the stage's
// opening times (a desk's hours); unset where the task gives none.
struct StayWindow {
  std::optional<TimePoint> opens;
  std::optional<TimePoint> closes;
};
[[nodiscard]] StayWindow stay_window(const TaskType& type, const Task& task);

}  // namespace mba::app
