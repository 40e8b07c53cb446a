#include "core/system_know_how.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <stdexcept>

#include "core/task_workspace.hpp"

namespace mba {

TaskStatus standard_result_mapping(const BehaviorResult& result) {
  switch (result.state) {
    case BehaviorState::Running: return TaskStatus::Active;
    case BehaviorState::Succeeded: return TaskStatus::Succeeded;
    case BehaviorState::Failed: return TaskStatus::Failed;
  }
  return TaskStatus::Active;
}

void SystemKnowHow::bind(std::string task_type, std::string behavior, ParameterTranslation translate,
                         ResultMapping map_result) {
  if (binding_for(task_type) != nullptr) {
    throw std::invalid_argument(fmt::format("SNOW: task type '{}' is already bound", task_type));
  }
  bindings_.push_back({std::move(task_type), std::move(behavior), std::move(translate), std::move(map_result)});
}

const BehaviorBinding* SystemKnowHow::binding_for(std::string_view task_type) const {
  const auto it =
      std::find_if(bindings_.begin(), bindings_.end(), [&](const auto& b) { return b.task_type == task_type; });
  return it == bindings_.end() ? nullptr : &*it;
}

std::vector<BehaviorActivation> SystemKnowHow::activations(std::span<const Task> selected) const {
  std::vector<BehaviorActivation> result;
  for (const Task& task : selected) {
    const BehaviorBinding* binding = binding_for(task.type);
    if (binding == nullptr) continue;
    Parameters params = binding->translate ? binding->translate(task) : task.params;
    const auto it = std::find_if(result.begin(), result.end(),
                                 [&](const BehaviorActivation& a) { return a.behavior == binding->behavior; });
    if (it == result.end()) {
      result.push_back({binding->behavior, task.id, std::move(params)});
    } else {  // `selected` is in id order: this task is newer
      it->task = task.id;
      it->params = std::move(params);
    }
  }
  return result;
}

void SystemKnowHow::report(TaskWorkspace& workspace, const Task& task, const BehaviorResult& result) const {
  const BehaviorBinding* binding = binding_for(task.type);
  const TaskStatus status =
      binding != nullptr && binding->map_result ? binding->map_result(result) : standard_result_mapping(result);
  try {
    workspace.set_progress(task.id, result.progress);
    const auto current = workspace.find(task.id);
    if (current && current->is_open() && current->status != status) workspace.set_status(task.id, status);
  } catch (const TaskError&) {
    // Removed or finished by another thread between the look and the change.
  }
}

}  // namespace mba
