#pragma once

#include <compare>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/parameters.hpp"
#include "core/sources.hpp"
#include "geometry/mission_time.hpp"

namespace mba {

struct TaskId {
  std::uint64_t value = 0;  // 0 is "no task"; the workspace numbers tasks from 1
  [[nodiscard]] explicit operator bool() const { return value != 0; }
  friend auto operator<=>(TaskId, TaskId) = default;
};

enum class TaskStatus { Pending, Active, Succeeded, Failed, Cancelled };

[[nodiscard]] std::string_view to_string(TaskStatus status);
// Succeeded, failed and cancelled tasks are done with: they no longer compete
// for selection and the trace no longer shows them.
[[nodiscard]] bool is_terminal(TaskStatus status);

// One node of the Dynamic Task Workspace's tree.
struct Task {
  TaskId id;
  std::string type;
  Parameters params;
  TaskId parent;
  std::vector<TaskId> children;
  TaskStatus status = TaskStatus::Pending;
  SourceId source;
  TimePoint created;
  TimePoint changed;
  double progress = 0.0;  // from the behavior carrying it out, in [0, 1]

  [[nodiscard]] bool is_open() const { return !is_terminal(status); }
};

}  // namespace mba
