#pragma once

#include <cstdint>

#include "core/percepts.hpp"
#include "nav/waypoints.hpp"
#include "scenario/scenario_spec.hpp"
#include "sim/simulator.hpp"

namespace mba {

// The simulated robot of a scenario, as both composition roots build it:
// the run in one process (`mba run`) and the simulator alone on the network
// (`mba sim --dds`), so that both simulate the same robot in the same world.
inline constexpr Duration kSimStep = std::chrono::milliseconds(20);
inline constexpr Duration kSensePeriod = std::chrono::milliseconds(100);
inline constexpr double kRobotRadius = 0.25;
// How far the robot's centre keeps from walls on the map it plans on: its
// radius and a margin. The evaluation's distances are measured on it too.
inline constexpr double kPlanningRadius = 0.32;

[[nodiscard]] sim::Simulator make_simulator(const ScenarioSpec& spec, const nav::WaypointMap& places,
                                            std::uint64_t seed);

// What the robot's sensors give now, as the decision layer sees it (no
// localization: that is the Localize behavior's). Reading the laser
// draws its noise, so the simulator is not const.
[[nodiscard]] Percepts sense(sim::Simulator& simulator, TimePoint now);

}  // namespace mba
