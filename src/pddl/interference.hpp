#pragma once

#include <vector>

#include "pddl/ground_task.hpp"

namespace mba::pddl {

// What one happening (an action's start or end, a timed literal) reads and
// writes. Two happenings at one instant that interfere (one changes what the
// other reads or writes) are mutually exclusive in PDDL 2.1: a plan must
// separate them in time. The validator and the planner share this rule.
struct Footprint {
  std::vector<int> reads;  // sorted, as every list here
  std::vector<int> adds;
  std::vector<int> deletes;
  std::vector<int> fluents_read;
  std::vector<int> fluents_assigned;  // assign, scale: order matters
  std::vector<int> fluents_added;     // increase, decrease: commute with each other
};

Footprint start_footprint(const GroundTask& task, const GroundAction& action);
Footprint end_footprint(const GroundTask& task, const GroundAction& action);
Footprint timed_literal_footprint(const GroundTimedLiteral& literal);

bool interfere(const Footprint& a, const Footprint& b);

}  // namespace mba::pddl
