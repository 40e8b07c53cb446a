#include "scenario/run_world.hpp"

#include "application/paper_application.hpp"
#include "scenario/scenario_simulator.hpp"

namespace mba {

RunWorld::RunWorld(const ScenarioSpec& spec)
    : places(spec.loaded_waypoints ? *spec.loaded_waypoints : nav::load_waypoints(spec.waypoints)),
      costs(places.map.grid, {.robot_radius = kPlanningRadius}),
      application(spec.loaded_application ? *spec.loaded_application : app::application_or_paper(spec.application)),
      sweeps(costs),
      model{places, costs, application, sweeps} {}

}  // namespace mba
