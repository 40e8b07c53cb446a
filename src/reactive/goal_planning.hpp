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
// can be met: the most valuable set that can, the others set aside with why,
// and those that no plan meets even alone.
struct GoalPlan {
  bool found = false;
  bool planner_failed = false;  // it could not run or answer: nothing is set aside then
  bool cancelled = false;
  // No plan even for the goals without a deadline alone: the state or the
  // planner is at fault, not the goals, and nothing is set aside.
  bool stuck = false;
  bool at_top_speed = false;  // the plan holds only if the robot goes at its top speed
  pddl::Plan plan;
  double makespan = 0.0;
  // What the plan is for: goals, or members of a combined goal kept alone.
  std::vector<Goal> kept;
  // The state's spare-time goals the plan also meets, in time it would
  // otherwise wait (State::spare_time), by id.
  std::vector<std::string> spare_time;
  // Goals (or members) that do not fit with the kept ones now: they stay
  // goals, and the next call considers them again with the others.
  std::vector<DroppedGoal> suspended;
  // Goals (or members) that no plan meets even alone: they can no longer be met.
  std::vector<DroppedGoal> unreachable;
  // Whether the kept set was chosen among all the sets (false past
  // kExactChoice goals with a deadline: a greedy choice).
  bool exact_choice = true;
  // The choice's checks spent their budget before it ended: it kept the
  // best set known to fit by then, and set the others aside.
  bool budget_spent = false;
  int calls = 0;
  int failures = 0;           // calls that gave no plan (a spare-time try aside: it is optional)
  std::size_t expanded = 0;   // states the built-in planner expanded, over every call
  std::size_t generated = 0;  // and the states it generated (each one evaluated)
  double cpu_seconds = 0.0;
  std::string summary;  // one line for the event log
};

struct GoalPlanningRequest {
  State now;  // at the robot's average speed: what plans are made with
  // Plan at the top speed only (the improvement of a plan that holds only there).
  bool at_top_speed = false;
  std::vector<Goal> goals;
  // Algorithm 1: when the plan cannot be mended after an action failed or
  // timed out, the goal that action served is set aside first.
  std::optional<std::string> drop_first;
  std::string drop_reason = "its action failed and no plan meets it with the others now";
  std::chrono::milliseconds time_limit{5000};  // of each planner call
  std::size_t max_expansions = 0;              // of each planner call; 0: none
  bool anytime = true;
  // What the choice's checks may spend together, beyond which it keeps the
  // best set known to fit (0: no bound). The states the built-in planner
  // generates (each one evaluated: the work, where expansions are not)
  // bound it the same on any machine; the time, on a robot, bounds it on
  // the wall clock. Planning the kept set is not counted: it always runs.
  std::size_t choice_states = 0;
  std::chrono::milliseconds choice_time_limit{0};
  // Some goals did not fit at the last call: the choice is made at once,
  // without first trying every goal together.
  bool known_conflict = false;
};

// Up to this many goals with a deadline (members of combined goals each
// counted), the set to keep is chosen exactly (goal_choice.hpp).
inline constexpr std::size_t kExactChoice = 10;

// Seconds a plan with the spare-time goals may end later than the plan
// without them and still be taken: the planner's own rounding, no more.
inline constexpr double kSpareTimeSlack = 1.0;

// Plans for all the goals at the average speed, then at the top speed. If
// neither gives a plan, some goals with a deadline cannot be met together:
// `drop_first` (the goal of an action that failed) is set aside first, and
// among the others the set to keep is chosen by choose_goals over the goals
// with a deadline alone (the goals without one never force one out: they
// go after, around or between them); the others are set aside, each with
// its reason, and those no plan meets even alone are unreachable. A
// combined goal is kept whole or as one of its members. Then the kept ones
// are planned with the goals without a deadline; when no plan fits those in
// yet, the plan is for the kept ones and the rest wait for the next call.
// When not even the goals without a deadline alone can be planned, nothing
// is set aside and the result is `stuck`. Last, a plan that waits somewhere
// is tried with the state's spare-time goals as well, and that plan taken
// when it ends no later (kSpareTimeSlack).
GoalPlan plan_for_goals(const pddl::Domain& domain, planner::Planner& planner, const GoalPlanningRequest& request,
                        std::stop_token stop);

}  // namespace mba::reactive
