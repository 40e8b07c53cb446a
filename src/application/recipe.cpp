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

namespace {

std::optional<TimePoint> time_param(const Task& task, const std::optional<std::string>& name) {
  if (!name) return std::nullopt;
  const auto* t = task.params.get<TimePoint>(*name);
  return t != nullptr ? std::optional{*t} : std::nullopt;
}

}  // namespace

StayWindow stay_window(const TaskType& type, const Task& task) {
  const Stage* stage = current_stage(type, task);
  if (stage == nullptr) return {};
  if (stage->stay.kind == StayRule::Kind::Seconds)
    return {time_param(task, stage->opens), time_param(task, stage->closes)};
  if (!type.period) return {};
  const auto start = time_param(task, type.period->start);
  const auto* duration = task.params.get<Duration>(type.period->duration);
  if (!start || duration == nullptr) return {start, std::nullopt};
  return {start, *start + *duration};
}

}  // namespace mba::app
