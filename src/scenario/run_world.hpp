#pragma once

#include "application/application.hpp"
#include "motivations/world_model.hpp"
#include "nav/cost_map.hpp"
#include "nav/sweep_cache.hpp"
#include "nav/waypoints.hpp"
#include "scenario/scenario_spec.hpp"

namespace mba {

// A run's world, each file loaded once from the scenario: the waypoints and
// their map, the costs the robot plans on, the application, the sweeps they
// share, and what the motivations see of it all (`model`). Stays where it is
// made: the model refers to the rest.
struct RunWorld {
  explicit RunWorld(const ScenarioSpec& spec);
  RunWorld(const RunWorld&) = delete;
  RunWorld& operator=(const RunWorld&) = delete;

  const nav::WaypointMap places;
  const nav::CostMap costs;
  const app::Application application;
  nav::SweepCache sweeps;
  const WorldModel model;
};

}  // namespace mba
