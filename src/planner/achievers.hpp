#pragma once

#include <vector>

#include "pddl/ground_task.hpp"

namespace mba::planner {

// For each atom, the actions that add it at their start or their end,
// ascending (an action that adds it at both is there twice): the achievers
// the landmark and deadline checks reason about.
std::vector<std::vector<int>> achievers_by_atom(const pddl::GroundTask& task);

}  // namespace mba::planner
