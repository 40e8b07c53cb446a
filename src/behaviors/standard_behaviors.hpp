#pragma once

#include "core/motivation.hpp"
#include "nav/occupancy_grid.hpp"

namespace mba::behaviors {

// The paper's six behavior-producing modules, by name: Move, Rest, Goto,
// Avoid, Wander, Localize. Localize needs the map.
void register_standard_behaviors(BehaviorRegistry& registry, const nav::OccupancyGrid& map);

// Highest first: Avoid subsumes everything, Rest holds the robot against
// Goto, Goto against Move and Wander. Localize gives no command.
[[nodiscard]] std::vector<std::string> default_subsumption_order();

}  // namespace mba::behaviors
