#include "application/planning_state.hpp"

#include <algorithm>

#include "nav/distance_table.hpp"

namespace mba::app {
namespace {

constexpr double kUnreachable = 1e6;  // metres: beyond any window

std::vector<nav::Waypoint> places_of(const PlanningModel& model, const nav::WaypointMap& map) {
  std::vector<nav::Waypoint> out = map.waypoints;
  if (model.dock_is_place && map.find(nav::kDockName) == nullptr) out.push_back(map.dock_place());
  return out;
}

}  // namespace

PlanningStateMaker::PlanningStateMaker(const Application& app, nav::SweepCache& sweeps, const nav::WaypointMap& places,
                                       PlanningSpeeds speeds, std::map<std::string, double, std::less<>> constants)
    : model_(*app.planning),
      places_(places_of(*app.planning, places)),
      to_places_(sweeps, places_),
      speeds_(speeds),
      constants_(std::move(constants)) {
  const nav::DistanceTable table(sweeps, places_);
  names_ = table.names();
  distances_.assign(table.size(), std::vector<double>(table.size(), 0.0));
  for (std::size_t i = 0; i < table.size(); ++i)
    for (std::size_t j = 0; j < table.size(); ++j) {
      const auto d = table.between(i, j);
      distances_[i][j] = i == j ? 0.0 : d ? *d + speeds_.leg_overhead : kUnreachable;
    }
  while (std::ranges::any_of(places_, [&](const nav::Waypoint& w) { return w.name == pose_name_; })) pose_name_ += "_";
}

reactive::State PlanningStateMaker::now(double time, Vec2 robot, double battery) const {
  std::string at;
  for (const auto& w : places_)
    if (distance(w.position, robot) <= w.radius) at = w.name;
  if (!at.empty()) return make(time, at, battery, nullptr);
  std::vector<double> pose;
  for (const auto& d : to_places_.from(robot)) pose.push_back(d ? *d + speeds_.leg_overhead : kUnreachable);
  return make(time, pose_name_, battery, &pose);
}

reactive::State PlanningStateMaker::at(const std::string& place, double time, double battery) const {
  return make(time, place, battery, nullptr);
}

reactive::State PlanningStateMaker::make(double time, const std::string& at, double battery,
                                         const std::vector<double>* pose) const {
  reactive::State s;
  s.time = time;
  reactive::ProblemPart& w = s.world;
  w.objects.push_back({model_.robot_object, model_.robot_type});
  for (const auto& name : names_) w.objects.push_back({name, model_.place_type});
  if (pose != nullptr) w.objects.push_back({pose_name_, model_.place_type});
  const auto slot = [&](std::string_view name) -> std::string {
    if (name == "robot") return model_.robot_object;
    return at;  // {place}: the only other slot the file may use here
  };
  w.facts.push_back(model_.at.fill(slot));
  for (const auto& f : model_.facts) w.facts.push_back(f.fill(slot));
  for (std::size_t i = 0; i < names_.size(); ++i)
    for (std::size_t j = 0; j < names_.size(); ++j)
      if (i != j) w.fluents.push_back({{model_.distance, {names_[i], names_[j]}}, distances_[i][j]});
  if (model_.to_dock) {
    const auto dock = std::ranges::find(names_, nav::kDockName);
    const auto d = static_cast<std::size_t>(dock - names_.begin());
    for (std::size_t i = 0; i < names_.size() && dock != names_.end(); ++i)
      w.fluents.push_back({{*model_.to_dock, {names_[i]}}, distances_[i][d]});
    if (pose != nullptr && dock != names_.end()) w.fluents.push_back({{*model_.to_dock, {pose_name_}}, (*pose)[d]});
  }
  if (pose != nullptr) {
    // Both ways, so that every move has its duration; but the robot cannot
    // be sent back to where it stood, which is no place: a move there is
    // out of reach. (Through it, a trip can look a little shorter than the
    // waypoints' distances, which come from another path search.)
    for (std::size_t i = 0; i < names_.size(); ++i) {
      w.fluents.push_back({{model_.distance, {pose_name_, names_[i]}}, (*pose)[i]});
      w.fluents.push_back({{model_.distance, {names_[i], pose_name_}}, kUnreachable});
    }
  }
  const auto number = [&](double speed) {
    return [&, speed](std::string_view name) -> std::optional<double> {
      if (name == "speed") return speed;
      if (name == "battery") return battery;
      if (const auto it = constants_.find(name); it != constants_.end()) return it->second;
      return std::nullopt;
    };
  };
  const bool faster = speeds_.top && *speeds_.top > speeds_.average;
  for (const auto& f : model_.fluents) {
    const pddl::Atom fluent = f.fluent.fill(slot);
    const double value = f.value.evaluate(number(speeds_.average));
    w.fluents.push_back({fluent, value});
    if (!faster) continue;
    const double fast = f.value.evaluate(number(*speeds_.top));
    if (fast != value) s.at_top_speed.push_back({fluent, fast});
  }
  for (const auto& f : model_.at_limits) {
    const pddl::Atom fluent = f.fluent.fill(slot);
    const double value = f.value.evaluate(number(faster ? *speeds_.top : speeds_.average));
    std::erase_if(s.at_top_speed, [&](const pddl::FluentValue& v) { return v.fluent == fluent; });
    s.at_top_speed.push_back({fluent, value});
  }
  for (const auto& spare : model_.spare_time) {
    if (spare.worth.evaluate(number(speeds_.average)) <= 0.0) continue;
    reactive::Goal g;
    for (const auto& a : spare.goal) {
      pddl::Atom atom = a.fill(slot);
      if (!g.id.empty()) g.id += ' ';
      g.id += pddl::call_text(atom.name, atom.args);
      g.part.goal.push_back(std::move(atom));
    }
    s.spare_time.push_back(std::move(g));
  }
  s.metric = model_.metric;
  return s;
}

}  // namespace mba::app
