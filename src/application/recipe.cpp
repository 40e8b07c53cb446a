#include "application/recipe.hpp"

namespace mba::app {

const Stage* current_stage(const TaskType& type, const Task& task) {
  if (type.recipe.empty()) return nullptr;
  if (const auto* name = task.params.get<std::string>("stage"))
    if (const Stage* s = type.stage(*name)) return s;
  return &type.recipe.front();
}

std::size_t stage_index(const TaskType& type, const Stage& stage) {
  return static_cast<std::size_t>(&stage - type.recipe.data());
}

std::optional<std::string> place_of(const Stage& stage, const Task& task) {
  const auto* w = task.params.get<WaypointRef>(stage.place);
  return w ? std::optional{w->name} : std::nullopt;
}

}  // namespace mba::app
