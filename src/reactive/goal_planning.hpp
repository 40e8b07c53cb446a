#pragma once

#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "pddl/model.hpp"
#include "pddl/plan.hpp"
#include "planner/planner.hpp"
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
  // No plan even for the goals without a deadline alone: the state or the
  // planner is at fault, not the goals, and nothing is dropped.
  bool stuck = false;
  bool at_top_speed = false;  // the plan holds only if the robot goes at its top speed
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
  State now;  // at the robot's average speed: what plans are made with
  // Plan at the top speed only (the improvement of a plan that holds only there).
  bool at_top_speed = false;
  std::vector<Goal> goals;
  // Algorithm 1: when the plan cannot be mended after an action failed or
  // timed out, the goal that action served goes first.
  std::optional<std::string> drop_first;
  std::string drop_reason = "its action failed and no plan reaches it any more";
  std::chrono::milliseconds time_limit{5000};
  std::size_t max_expansions = 0;
  bool anytime = true;
};

// Plans for all the goals at the average speed, then at the top speed. If
// neither gives a plan, some goals with a deadline cannot be met:
// `drop_first` (the goal of an action that failed) goes first if it has a
// deadline, then the most valuable set of the others that a plan meets is
// kept (the highest sum of priorities, then the most goals, then the set
// whose last deadline comes first, then the earliest requested), and the
// rest are dropped, each with its reason. A goal without a deadline is
// never dropped, only planned after the rest; when not even those alone
// can be planned, nothing is dropped and the result is `stuck`.
GoalPlan plan_for_goals(const pddl::Domain& domain, planner::Planner& planner, const GoalPlanningRequest& request,
                        std::stop_token stop);

}  // namespace mba::reactive
