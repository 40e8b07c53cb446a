#include "motivations/world_model.hpp"

#include "motivations/paper_tasks.hpp"

namespace mba {

std::optional<Vec2> WorldModel::position_of(const std::string& name) const {
  if (name == tasks::kDock) return places.dock.position;
  if (const nav::Waypoint* w = places.find(name)) return w->position;
  return std::nullopt;
}

double WorldModel::radius_of(const std::string& name) const {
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

std::optional<std::string> next_location(const Task& task) {
  const auto waypoint = [&](const char* key) -> std::optional<std::string> {
    const auto* w = task.params.get<WaypointRef>(key);
    return w ? std::optional{w->name} : std::nullopt;
  };
  if (task.type == tasks::kGuard) return waypoint("area");
  if (task.type == tasks::kRecharge) return std::string{tasks::kDock};
  if (task.type == tasks::kDeliver) {
    const auto* stage = task.params.get<std::string>("stage");
    return stage != nullptr && *stage == tasks::kStageGive ? waypoint("to") : waypoint("from");
  }
  return std::nullopt;
}

}  // namespace mba
