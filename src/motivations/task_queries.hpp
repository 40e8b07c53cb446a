#pragma once

#include <string_view>
#include <vector>

#include "core/task_workspace.hpp"

namespace mba {

// The open tasks of one type, in id order.
[[nodiscard]] std::vector<Task> open_tasks(const TaskWorkspace& workspace, std::string_view type);
// Whether the sources' recommendations select the task (the Selection rule,
// docs/SELECTION.md), as a motivation sees it before the behavior layer does.
[[nodiscard]] bool is_desired(const TaskWorkspace& workspace, TaskId task);
// Makes an open task done with, ignoring one that another module has
// finished or removed meanwhile.
void finish(TaskWorkspace& workspace, TaskId task, TaskStatus status);

}  // namespace mba
