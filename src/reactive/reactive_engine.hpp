#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "pddl/model.hpp"
#include "planner/planner.hpp"
#include "reactive/goal.hpp"
#include "reactive/goal_planning.hpp"
#include "reactive/planned_action.hpp"

namespace mba::reactive {

struct EngineOptions {
  // ActionTimedOut: an action running this much longer than planned
  // (fraction of its duration, plus seconds).
  double timeout_margin = 0.5;
  double timeout_slack = 15.0;
  // The planner's latency in simulated runs: a stated figure (seconds), or
  // the call's measured CPU time when empty. Results arrive that much later.
  std::optional<double> latency = 1.0;
  // Real time: calls run on a thread and arrive when they finish.
  bool threaded = false;
  // Each call's limits: the time (real time only), and the built-in
  // planner's states, which alone bound simulated calls: determinism over speed.
  std::chrono::milliseconds time_limit{5000};
  std::size_t max_expansions = 100'000;
  // What the checks of one choice of goals may spend together
  // (GoalPlanningRequest): states the built-in planner generates, and the
  // time (real time only); 0: no bound.
  std::size_t choice_states = 2'000'000;
  std::chrono::milliseconds choice_time_limit{15'000};
  bool anytime = true;
  // The same action failing or timing out this many times in a row, with no
  // goal added, removed or reached in between, stalls the plan.
  int misses_to_stall = 2;
};

// What the engine did, for the event log.
struct EngineNotice {
  double time = 0.0;
  // "planner_call", "goal_suspended", "goal_resumed", "goal_cancelled",
  // "plan_invalid", "plan_stalled", "planner_stuck", "plan_preempted"
  std::string kind;
  std::string goal;  // for goal_suspended, goal_resumed, goal_cancelled
  std::string text;
};

// Algorithm 1 of the paper as an event-driven engine. It holds the plan P,
// the goals G, the current action a and the state S, and answers the events
// NewGoal, CancelledGoal, ActionCompleted, ActionFailed, SensedData and
// ActionTimedOut. Planner calls are asynchronous: an event that needs a plan
// starts a call, whose result arrives later (after the stated latency, or
// when its thread finishes), and a newer event cancels a call still running.
// Until a result arrives the previous plan stands.
//
// A goal that does not fit with the others is not cancelled: it is
// suspended (set aside, with why), stays among the goals, and every later
// call considers it again with the others. A goal ends here only when it
// can no longer be met: no plan reaches it even alone, or its window
// closed while it was set aside ("goal_cancelled").
class ReactiveEngine {
 public:
  ReactiveEngine(const pddl::Domain& domain, planner::Planner& planner, EngineOptions options = {});
  ~ReactiveEngine();
  ReactiveEngine(const ReactiveEngine&) = delete;
  ReactiveEngine& operator=(const ReactiveEngine&) = delete;

  // A new goal, or one given again (the same id): plans again.
  void new_goal(Goal goal, const State& now);
  // What a goal adds to the problem moved on (a stage of it done, the robot
  // holding it): the plan stands, and the next call plans with the new part.
  void update_goal(Goal goal);
  // A goal withdrawn, or achieved (the DTW says which); `why` goes in the log.
  void cancelled_goal(const std::string& id, const State& now, const std::string& why = "cancelled");
  void action_completed(const State& now);
  void action_failed(const State& now);
  // SensedData: replans only when the rest of the plan, from `projected`
  // (the state at the end of the current action, as the robot's progress
  // now says it will be), is invalid.
  void sensed(const State& now, const State& projected);
  // Time passes: delivers a planner result that is due, and raises
  // ActionTimedOut for an action running too long.
  void tick(const State& now);
  // Operating conditions changed (the robot was away charging): plan again
  // from `now` for the same goals.
  void replan(const std::string& reason, const State& now);
  // The plan makes no progress (`why`): it is dropped, and the engine plans
  // again only at the next event that gives it reason to (a goal added,
  // removed or reached, replan()). Its goals stay.
  void stall(const std::string& why, double now);
  // Forgets goals, plan and any call (the planner is switched off).
  void clear();

  [[nodiscard]] const PlannedAction* current() const;
  [[nodiscard]] const std::vector<PlannedAction>& plan() const { return plan_; }
  [[nodiscard]] const std::vector<Goal>& goals() const { return goals_; }
  // The goals (or members of combined goals) set aside, by id, with why.
  [[nodiscard]] const std::map<std::string, std::string>& suspended() const { return suspended_; }
  [[nodiscard]] bool planning() const { return call_ != nullptr; }
  [[nodiscard]] bool stalled() const { return stalled_; }
  [[nodiscard]] int calls() const { return calls_; }
  [[nodiscard]] int failures() const { return failures_; }
  // The CPU time of the answers used (a first plan and its improvement are
  // each one), in all and the longest.
  [[nodiscard]] double cpu_seconds() const { return cpu_seconds_; }
  [[nodiscard]] double longest_call_seconds() const { return longest_call_; }
  std::vector<EngineNotice> take_notices();

 private:
  struct Call;

  void request(const std::string& reason, const State& now, std::optional<std::string> drop_first = {},
               std::string drop_reason = "its action failed and no plan meets it with the others now");
  void cancel_call();
  // `improvement`: the anytime plan for a first plan's kept goals.
  void adopt(const GoalPlan& result, const std::string& reason, double origin, double now, bool improvement);
  // What a call that chose among the goals set aside, resumed and ended.
  void take_choice(const GoalPlan& result, double now);
  // A goal (or a member) that can no longer be met: gone, with why.
  void end_goal(const std::string& id, const std::string& why, double now);
  // Goals set aside whose window has closed: they can no longer be met.
  void end_closed(double now);
  [[nodiscard]] const Goal* find_goal(const std::string& id) const;
  bool projection_valid(const State& projected) const;
  // An action failed or timed out: true when that stalls the plan.
  bool missed(const PlannedAction& a, double now, const std::string& how);
  void progress() { misses_.clear(); }

  const pddl::Domain& domain_;
  planner::Planner& planner_;
  EngineOptions options_;
  std::vector<Goal> goals_;
  std::map<std::string, std::string> suspended_;
  std::vector<std::string> planned_for_;  // the goals of the plan, by id
  std::vector<PlannedAction> plan_;
  std::size_t index_ = 0;
  double current_since_ = 0.0;
  std::unique_ptr<Call> call_;
  std::vector<EngineNotice> notices_;
  int calls_ = 0;
  int failures_ = 0;
  double cpu_seconds_ = 0.0;
  double longest_call_ = 0.0;
  std::map<std::string, int> misses_;  // by action, since the last progress
  bool stalled_ = false;
  bool plan_at_top_speed_ = false;
};

}  // namespace mba::reactive
