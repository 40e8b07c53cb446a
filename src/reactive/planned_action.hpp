#pragma once

#include <string>
#include <vector>

#include "pddl/plan.hpp"
#include "reactive/goal.hpp"

namespace mba::reactive {

// One step of the plan P, in mission time: the action a that whoever hosts
// the engine turns into what the robot does.
struct PlannedAction {
  pddl::PlanStep step;  // as the plan has it: its time is the plan's
  // The goal it serves: the goal whose object it names, or for an action
  // that names none (a move) the next one's.
  std::string goal;
  double start = 0.0;     // planned, mission seconds
  double duration = 0.0;  // planned

  [[nodiscard]] double end() const { return start + duration; }
  [[nodiscard]] std::string describe() const { return step.signature(); }  // "(goto r p1 p6)"
};

// The plan as actions in mission time, `origin` being the mission time of
// the plan's zero.
std::vector<PlannedAction> to_actions(const pddl::Plan& plan, double origin, const std::vector<Goal>& goals);

}  // namespace mba::reactive
