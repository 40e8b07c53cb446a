#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "application/planning_state.hpp"
#include "application/robot_action.hpp"
#include "application/task_goals.hpp"
#include "core/motivation.hpp"
#include "core/settings.hpp"
#include "motivations/drain_estimate.hpp"
#include "motivations/speed_estimate.hpp"
#include "motivations/world_model.hpp"
#include "pddl/model.hpp"
#include "planner/planner.hpp"
#include "planner/planner_factory.hpp"
#include "reactive/reactive_engine.hpp"

namespace mba {

// Plan (rational): the paper's planner as one motivational source among
// others. It turns the DTW's high-level tasks into goals and the robot's
// place and the time into the state, as the application's planning model
// says, and the events of the DTW into Algorithm 1's; the plan's current
// action becomes a ProceedTo (source P) or, for an action that holds the
// robot (a Guard, charging at the dock), a Rest, and it discourages Select Task's choices that
// contradict the plan. Switched off, failing or waiting for the planner, it
// recommends nothing and Select Task leads. While a Recharge is open it
// stands back: charging beats everything.
//
// A goal the planner sets aside (it does not fit with the others now) is
// not cancelled: Plan discourages its tasks, saying why, so that Select
// Task and Rest leave them alone while Plan's view stands, and the next
// call considers it again. Standing back (no plan, stalled, switched off,
// charging), Plan withdraws those discouragements too: the tasks are the
// instinctual sources' again. A goal the planner finds can no longer be
// met ends, cancelled, with the reason in the event log.
class PlanMotivation final : public Motivation {
 public:
  // Its settings are declared where they are read (`mba settings` lists
  // them; docs/SCENARIOS.md). `engines`: the engines a run can name (the
  // standard ones when null; a run adds "remote", a planner process). Throws
  // std::invalid_argument when enabled for an application that has no
  // planning model, SettingError for a setting it refuses.
  PlanMotivation(const WorldModel& world, Settings& settings, const planner::EngineRegistry* engines = nullptr);
  ~PlanMotivation() override;

  SourceKind kind() const override { return SourceKind::Rational; }
  Duration period() const override { return period_; }
  void tick(MotivationContext& context) override;

  void set_enabled(bool on) { enabled_ = on; }
  [[nodiscard]] bool enabled() const { return enabled_; }
  [[nodiscard]] int calls() const;
  [[nodiscard]] int failures() const;
  // The planner's CPU time, in all and its longest call.
  [[nodiscard]] double cpu_seconds() const { return engine_ ? engine_->cpu_seconds() : 0.0; }
  [[nodiscard]] double longest_call_seconds() const { return engine_ ? engine_->longest_call_seconds() : 0.0; }
  // How often Survive's recharge took the robot away from a plan under way
  // (the plan let the battery down to Survive's threshold).
  [[nodiscard]] int preemptions() const { return preemptions_; }
  // What the planner did since the last call, for the event log.
  std::vector<reactive::EngineNotice> take_notices();

 private:
  reactive::State state_now(const MotivationContext& c) const;
  void note_preemption(const MotivationContext& c, double now);
  // The robot standing still away from every task while following the plan:
  // the plan makes no progress, and Plan stands back.
  void watch_stand_still(const MotivationContext& c, const reactive::State& now);
  [[nodiscard]] bool at_a_task(const MotivationContext& c) const;
  void follow_progress(MotivationContext& c, const reactive::State& now);
  // The goals the DTW's tasks make now.
  [[nodiscard]] std::vector<app::TaskGoal> wanted_goals(const MotivationContext& c, double now) const;
  // Gives the engine the new parts of goals it has.
  void refresh_goals(std::vector<app::TaskGoal>& wanted);
  // Tells the engine of the goals added and ended.
  void sync_goals(MotivationContext& c, std::vector<app::TaskGoal> wanted, const reactive::State& now);
  void apply_cancellations(MotivationContext& c);
  void express(MotivationContext& c);
  // Leaves a goal it can no longer meet to the others: its tasks stay open.
  void give_up(MotivationContext& c, const std::vector<TaskId>& tasks);
  void withdraw(MotivationContext& c);
  // The current action as the robot does it; nothing without a plan.
  [[nodiscard]] std::optional<app::RobotAction> current_action() const;
  // The open tasks of the types that plan, in id order, but those that name
  // a place the planning model lacks (the dock, where the model has no
  // dock): no plan could meet them, and they would stall the others.
  [[nodiscard]] std::vector<Task> planned_tasks(const TaskWorkspace& dtw) const;
  // The waypoint a task names that is no place of the planning model.
  [[nodiscard]] std::optional<std::string> unplannable_place(const Task& task) const;
  // Says once, per task, that one is left to Select Task and why.
  void note_unplannable(const TaskWorkspace& dtw, double now);
  // The first still open of the tasks a goal stands for.
  [[nodiscard]] std::optional<Task> open_task_of(const TaskWorkspace& dtw, const std::string& goal) const;
  // The tasks a goal, or a member of a combined goal, stands for.
  [[nodiscard]] const std::vector<TaskId>* tasks_of(const std::string& goal) const;
  // Discourages the tasks of the goals set aside, and no others.
  void discourage_set_aside(MotivationContext& c);
  // Ends every discouragement of the goals set aside.
  void release_set_aside(MotivationContext& c);
  // Ends the goals set aside whose period began with the robot away: no
  // plan can meet them any more.
  void end_missed_periods(MotivationContext& c, double now);
  // The move under way, for the speed the robot makes; on arrival, plans
  // are made again at that speed when it differs from the one in use.
  void track_move(const reactive::State& now);
  void arrived(const reactive::State& now);
  // On arrival: plans count the battery's drain as measured, when the
  // application lets them and the figure has moved.
  void adopt_measured_drain(const reactive::State& now);

  const WorldModel& world_;
  const app::Application& app_;
  Duration period_;
  bool enabled_ = false;
  app::PlanningSpeeds speeds_;  // the average: what plans are made with now (measured, once it can be)
  bool measure_speed_ = false;
  double speed_margin_ = 0.9;
  SpeedEstimate speed_estimate_;
  DrainEstimate drain_estimate_;
  std::map<std::string, double, std::less<>> constants_;
  std::unique_ptr<app::PlanningStateMaker> states_;  // made on the first call with the planner on
  std::unique_ptr<app::GoalMaker> goal_maker_;
  std::unique_ptr<planner::Planner> planner_;
  std::unique_ptr<reactive::ReactiveEngine> engine_;
  std::map<std::string, std::vector<TaskId>> tasks_of_goal_;
  std::map<std::string, std::vector<TaskId>> tasks_of_member_;  // members of combined goals, one task each
  std::map<TaskId, std::string> set_aside_;                     // discouraged, with why
  std::map<std::string, reactive::Goal> goals_;                 // as last given to the engine
  std::vector<reactive::EngineNotice> notices_;
  TaskId proceed_{};
  TaskId rest_{};
  double rest_since_ = 0.0;  // mission seconds
  std::set<TaskId> discouraged_;
  bool suspended_ = false;
  int preemptions_ = 0;
  double stand_still_limit_ = 30.0;
  Vec2 still_at_{};
  TimePoint still_since_{};
  std::map<TaskId, std::string> stages_;  // as last seen: a task moving on is an event
  std::set<TaskId> unplannable_noted_;
  // Tasks whose goals it can no longer meet: not cancelled but left open to
  // the other motivations (a Guard done late is still done), below its plan.
  std::set<TaskId> given_up_;
};

}  // namespace mba
