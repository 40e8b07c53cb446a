#pragma once

#include <optional>
#include <string>
#include <vector>

#include "application/application.hpp"
#include "geometry/vec2.hpp"
#include "nav/cost_map.hpp"
#include "nav/distances_to_places.hpp"
#include "nav/sweep_cache.hpp"
#include "nav/waypoints.hpp"
#include "reactive/goal.hpp"

namespace mba::app {

struct PlanningSpeeds {
  double average = 0.4;  // m/s: what plans are made with
  // m/s: a goal with a deadline is given up only when not even this reaches it.
  std::optional<double> top = 0.5;
  // Metres added to each leg (the robot slows down at a waypoint), so that
  // a plan goes straight rather than through a waypoint on the way.
  double leg_overhead = 1.0;
};

// The state S from what the robot senses, in the terms of the
// application's planning model: the waypoints (and the dock, if the model
// says so) as places with the
// shortest-path distance between every pair, the robot at the one it is at
// or at its pose as a place of its own, the robot's facts and fluents.
class PlanningStateMaker {
 public:
  // `app` must outlive it and have a planning model.
  // The distances come from the sweeps of `sweeps`, which must outlive it.
  PlanningStateMaker(const Application& app, nav::SweepCache& sweeps, const nav::WaypointMap& places,
                     PlanningSpeeds speeds, std::map<std::string, double, std::less<>> constants);

  // The robot at `robot`: at the waypoint whose radius it is within, else
  // at its pose as a place, as far from each waypoint as the path planner
  // says, so that a plan made now starts with the move from here and a move
  // under way keeps its progress.
  [[nodiscard]] reactive::State now(double time, Vec2 robot, double battery) const;
  // The robot at the waypoint `place` at `time` (where a move under way ends).
  [[nodiscard]] reactive::State at(const std::string& place, double time, double battery) const;
  // Plans from now on assume `speed` (m/s) as the robot's average.
  void set_average_speed(double speed) { speeds_.average = speed; }
  // Plans from now on take `value` for the constant `name` (a measured figure).
  void set_constant(const std::string& name, double value) { constants_[name] = value; }

 private:
  reactive::State make(double time, const std::string& at, double battery, const std::vector<double>* pose) const;

  const PlanningModel& model_;
  std::vector<nav::Waypoint> places_;  // the waypoints, and the dock when the model plans with it
  nav::DistancesToPlaces to_places_;
  PlanningSpeeds speeds_;
  std::map<std::string, double, std::less<>> constants_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> distances_;  // [from][to], metres with the leg overhead
  std::string pose_name_ = "here";
};

}  // namespace mba::app
