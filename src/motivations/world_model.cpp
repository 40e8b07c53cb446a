#include "motivations/world_model.hpp"

#include "application/recipe.hpp"
#include "motivations/framework_tasks.hpp"

namespace mba {

std::optional<Vec2> WorldModel::position_of(const std::string& name) const {
  if (name == tasks::kDock) return places.dock.position;
  if (const nav::Waypoint* w = places.find(name)) return w->position;
  return std::nullopt;
}

double WorldModel::radius_of(const std::string& name) const {
  if (name == tasks::kDock) return places.dock_place().radius;
  if (const nav::Waypoint* w = places.find(name)) return w->radius;
  return 0.5;
}

bool WorldModel::is_at(const std::string& name, Vec2 robot) const {
  const auto p = position_of(name);
  return p && distance(*p, robot) <= radius_of(name);
}

bool WorldModel::is_near(const std::string& name, Vec2 robot, double slack) const {
  const auto p = position_of(name);
  return p && distance(*p, robot) <= radius_of(name) + slack;
}

bool WorldModel::is_high_level(std::string_view type) const {
  if (type == tasks::kRecharge) return true;
  const app::TaskType* t = application.find(type);
  return t != nullptr && !t->recipe.empty();
}

std::optional<std::string> WorldModel::next_location(const Task& task) const {
  if (task.type == tasks::kRecharge) return std::string{tasks::kDock};
  const app::TaskType* type = type_of(task);
  if (type == nullptr) return std::nullopt;
  const app::Stage* stage = app::current_stage(*type, task);
  return stage != nullptr ? app::place_of(*stage, task) : std::nullopt;
}

}  // namespace mba
