#pragma once

#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "pddl/model.hpp"
#include "pddl/plan.hpp"
#include "planner/planner.hpp"
#include "planner/robot_problem.hpp"
#include "reactive/goal.hpp"

namespace mba::reactive {

struct DroppedGoal {
  Goal goal;
  std::string reason;
};

// The answer to "plan for these goals from this state", when not every goal
// can be met: the most valuable set that can, and the others with why.
struct GoalPlan {
  bool found = false;
  bool planner_failed = false;  // it could not run or answer: nothing is dropped then
  bool cancelled = false;
  pddl::Plan plan;
  double makespan = 0.0;
  std::vector<Goal> kept;
  std::vector<DroppedGoal> dropped;
  int calls = 0;
  int failures = 0;  // calls that gave no plan
  double cpu_seconds = 0.0;
  std::string summary;  // one line for the event log
};

struct GoalPlanningRequest {
  planner::RobotWorld world;
  planner::RobotNow now;
  std::vector<Goal> goals;
  // Algorithm 1: when the plan cannot be mended after an action failed or
  // timed out, the goal that action served goes first.
  std::optional<std::string> drop_first;
  std::string drop_reason = "its action failed and no plan reaches it any more";
  std::chrono::milliseconds time_limit{5000};
  std::size_t max_expansions = 0;
  bool anytime = true;
};

// Plans for all the goals; if that fails, drops `drop_first`, then the goal
// whose removal (lowest priority first) gives a plan, then the lowest
// priority one, until a plan exists or no goal is left.
GoalPlan plan_for_goals(const pddl::Domain& domain, planner::Planner& planner, const GoalPlanningRequest& request,
                        std::stop_token stop);

}  // namespace mba::reactive
