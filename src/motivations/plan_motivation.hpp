#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "core/motivation.hpp"
#include "motivations/world_model.hpp"
#include "nav/distances_to_places.hpp"
#include "pddl/model.hpp"
#include "planner/planner.hpp"
#include "planner/planner_factory.hpp"
#include "reactive/reactive_engine.hpp"

namespace mba {

// Plan (rational): the paper's planner as one motivational source among
// others. It turns the DTW's Deliver-Message and Guard tasks into goals,
// the robot's nearest waypoint and the time into the state, and the events
// of the DTW into Algorithm 1's; the plan's current action becomes a
// ProceedTo (source P) or, during a Guard, a Rest, and it discourages
// Select Task's choices that contradict the plan. Switched off, failing or
// waiting for the planner, it recommends nothing and Select Task leads.
// While a Recharge is open it stands back: charging beats everything.
class PlanMotivation final : public Motivation {
 public:
  // Settings (all optional): enabled, engine (builtin | external | a preset),
  // command, speed (m/s the plan assumes), top_speed (m/s: a Guard is given
  // up only when not even this reaches it), message_seconds, guard_early
  // (seconds before a Guard's start the robot may take up position),
  // latency (seconds, or "measured"), time_limit, max_expansions,
  // timeout_margin, timeout_slack, priorities {guard, delivery},
  // stand_still (seconds the robot may stand still away from every task
  // before Plan stands back), period. `others` makes the engines the
  // planner module does not know ("remote": a planner process).
  PlanMotivation(const WorldModel& world, const PluginConfig& config, const planner::PlannerMaker& others = {});
  ~PlanMotivation() override;

  SourceKind kind() const override { return SourceKind::Rational; }
  Duration period() const override { return period_; }
  void tick(MotivationContext& context) override;

  void set_enabled(bool on) { enabled_ = on; }
  [[nodiscard]] bool enabled() const { return enabled_; }
  [[nodiscard]] int calls() const;
  [[nodiscard]] int failures() const;
  // What the planner did since the last call, for the event log.
  std::vector<reactive::EngineNotice> take_notices();

 private:
  planner::RobotNow robot_now(const MotivationContext& c) const;
  // The robot standing still away from every task while following the plan:
  // the plan makes no progress, and Plan stands back.
  void watch_stand_still(const MotivationContext& c, const planner::RobotNow& now);
  [[nodiscard]] bool at_a_task(const MotivationContext& c) const;
  void follow_progress(MotivationContext& c, const planner::RobotNow& now);
  void sync_goals(MotivationContext& c, const planner::RobotNow& now);
  void apply_cancellations(MotivationContext& c);
  void express(MotivationContext& c);
  void withdraw(MotivationContext& c);
  std::optional<reactive::Goal> goal_of(const Task& task) const;
  std::string goal_name(const Task& task, char prefix) const;

  const WorldModel& world_;
  nav::DistancesToPlaces distances_;
  double leg_overhead_ = 1.0;
  Duration period_;
  bool enabled_ = false;
  double speed_ = 0.4;
  double guard_early_ = 10.0;
  reactive::GoalPriorities priorities_;
  pddl::Domain domain_;
  std::unique_ptr<planner::Planner> planner_;
  std::unique_ptr<reactive::ReactiveEngine> engine_;
  std::map<std::string, TaskId> task_of_goal_;
  std::vector<reactive::EngineNotice> notices_;
  TaskId proceed_{};
  TaskId rest_{};
  std::set<TaskId> discouraged_;
  bool suspended_ = false;
  double stand_still_limit_ = 30.0;
  Vec2 still_at_{};
  TimePoint still_since_{};
  std::optional<std::string> carrying_;  // as last seen: a message got is an event
};

}  // namespace mba
