#pragma once

#include <string>
#include <variant>
#include <vector>

#include "planner/robot_problem.hpp"

namespace mba::reactive {

// The paper's "preferences among goals": charging beats everything, a Guard
// beats a delivery. A scenario may set other values.
struct GoalPriorities {
  double guard = 10.0;
  double delivery = 1.0;
};

// One goal G of Algorithm 1: a high-level task the plan must achieve. `id`
// is its name in the PDDL problem (a message or guard object).
struct Goal {
  std::string id;
  double priority = 1.0;
  std::variant<planner::DeliveryGoal, planner::GuardGoal> what;
};

// The goals as the robot problem generator takes them.
planner::RobotGoals to_robot_goals(const std::vector<Goal>& goals);

}  // namespace mba::reactive
