#pragma once

#include <vector>

#include "pddl/ground_task.hpp"

namespace mba::planner {

// A fact that every action touching it holds exactly for its duration: it
// needs the fact at start, deletes it at start and gives it back at end, and
// no timed literal touches it. Those actions never overlap: the fact is a
// resource of one unit (the robot's `idle`, an antenna's `available`).
struct UnitResource {
  int atom = -1;
  std::vector<int> actions;  // every action that holds it, ascending
};

// Every unit resource of the task, by atom, ascending.
std::vector<UnitResource> find_unit_resources(const pddl::GroundTask& task);

}  // namespace mba::planner
