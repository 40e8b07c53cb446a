#include "motivations/task_queries.hpp"

#include "core/selection.hpp"

namespace mba {

std::vector<Task> open_tasks(const TaskWorkspace& workspace, std::string_view type) {
  return workspace.query({.type = std::string{type}, .open_only = true});
}

bool is_desired(const TaskWorkspace& workspace, TaskId task) {
  const auto t = workspace.find(task);
  if (!t || !t->is_open()) return false;
  return is_selected(desirability_of(workspace.recommendations(task), workspace.sources()));
}

void finish(TaskWorkspace& workspace, TaskId task, TaskStatus status) {
  const auto t = workspace.find(task);
  if (!t || !t->is_open()) return;
  try {
    workspace.set_status(task, status);
  } catch (const TaskError&) {
    // Finished by another thread between the look and the change.
  }
}

}  // namespace mba
