#pragma once

#include <optional>
#include <string>

#include "application/application.hpp"
#include "core/task.hpp"
#include "nav/cost_map.hpp"
#include "nav/sweep_cache.hpp"
#include "nav/waypoints.hpp"

namespace mba {

// What the motivations know of the world: the named places, the dock, the
// map the robot plans on, and the application: what it can be asked to do.
struct WorldModel {
  const nav::WaypointMap& places;
  const nav::CostMap& costs;
  const app::Application& application;
  // The sweeps of `costs`, made once for the run and shared by whoever
  // needs the distances from the places (the planner's model, Survive).
  nav::SweepCache& sweeps;

  // The position of a waypoint (or the dock); nothing for an unknown name.
  [[nodiscard]] std::optional<Vec2> position_of(const std::string& name) const;
  // How close counts as being there (the waypoint's radius; 0.5 m for the dock).
  [[nodiscard]] double radius_of(const std::string& name) const;
  [[nodiscard]] bool is_at(const std::string& name, Vec2 robot) const;
  // At the place give or take `slack` metres beyond its radius: still there
  // for what the robot does, though Avoid or people jostle it.
  [[nodiscard]] bool is_near(const std::string& name, Vec2 robot, double slack = kJostle) const;

  // Whether Select Task chooses among tasks of this type: the
  // application's, and the framework's Recharge.
  [[nodiscard]] bool is_high_level(std::string_view type) const;
  // The application's declaration of a type; nothing for the framework's.
  [[nodiscard]] const app::TaskType* type_of(const Task& task) const { return application.find(task.type); }
  // Where a high-level task needs the robot next: the place of the stage of
  // its recipe it is at (a Guard's area; a Deliver-Message's `from` until
  // the message is got, `to` after), the dock for a Recharge. Nothing for
  // other tasks.
  [[nodiscard]] std::optional<std::string> next_location(const Task& task) const;

  // How far from a place the robot may be pushed and still count as there.
  static constexpr double kJostle = 0.3;
};

}  // namespace mba
