#include "core/task_event.hpp"

#include <algorithm>

namespace mba {

std::string_view to_string(TaskEventKind kind) {
  switch (kind) {
    case TaskEventKind::Added: return "task_added";
    case TaskEventKind::Modified: return "task_modified";
    case TaskEventKind::StatusChanged: return "task_status";
    case TaskEventKind::Removed: return "task_removed";
    case TaskEventKind::RecommendationChanged: return "recommendation";
  }
  return "unknown";
}

bool TaskEventFilter::matches(const TaskEvent& event) const {
  if (!kinds.contains(event.kind)) return false;
  if (type && event.task.type != *type) return false;
  if (subtree && event.task.id != *subtree &&
      std::find(event.ancestors.begin(), event.ancestors.end(), *subtree) == event.ancestors.end()) {
    return false;
  }
  return true;
}

}  // namespace mba
