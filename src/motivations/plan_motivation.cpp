#include "motivations/plan_motivation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "application/recipe.hpp"
#include "motivations/framework_tasks.hpp"
#include "motivations/task_queries.hpp"
#include "nav/waypoints.hpp"
#include "planner/planner_factory.hpp"

namespace mba {
namespace {

bool same_times(const reactive::ProblemPart& a, const reactive::ProblemPart& b) {
  return std::ranges::equal(a.timed, b.timed, [](const reactive::TimedFact& x, const reactive::TimedFact& y) {
    return x.at == y.at && x.atom == y.atom && x.holds == y.holds;
  });
}

reactive::EngineOptions engine_options(Settings& s) {
  reactive::EngineOptions o;
  o.timeout_margin = s.number("timeout_margin", o.timeout_margin, {0, 100},
                              "an action running longer than planned x (1 + margin) + slack has timed out");
  o.timeout_slack = s.number("timeout_slack", o.timeout_slack, {0, 86400}, "seconds: see timeout_margin");
  const nlohmann::json latency = s.value("latency", "seconds or \"measured\"",
                                         "the planner's latency in simulated time (default 1), or its CPU time");
  const bool measured = latency.is_string() && latency.get<std::string>() == "measured";
  const bool in_range = latency.is_number() && latency.get<double>() >= 0.0 && latency.get<double>() <= 86400.0;
  if (!latency.is_null() && !measured && !in_range)
    throw SettingError(s.part(), "latency",
                       fmt::format("latency: expected seconds from 0 to 86400 or measured, got {}", latency.dump()));
  if (measured) o.latency.reset();
  if (in_range) o.latency = latency.get<double>();
  o.time_limit = std::chrono::milliseconds(static_cast<long>(
      1000.0 * s.number("time_limit", 5.0, {0.001, 86400},
                        "seconds a call may take (real time: simulated calls keep to max_expansions)")));
  o.max_expansions = static_cast<std::size_t>(
      s.natural("max_expansions", o.max_expansions, "the built-in planner's states per call: the same plan anywhere"));
  o.choice_states = static_cast<std::size_t>(
      s.natural("choice_states", o.choice_states,
                "the built-in planner's generated states all the checks of one choice of goals may take; 0: no bound"));
  const double choice_seconds = s.number("choice_time_limit", 15.0, {0, 86400},
                                         "seconds all the checks of one choice may take (real time); 0: none");
  o.choice_time_limit = std::chrono::milliseconds(static_cast<long>(1000.0 * choice_seconds));
  o.threaded = s.flag("threaded", false, "calls on a thread of their own (real-time runs)");
  o.anytime = s.flag("anytime", true, "after a first plan, look for a better one for the same goals");
  return o;
}

// The goals' values by task type.
std::map<std::string, double, std::less<>> priorities_of(const app::Application& app, Settings& s) {
  std::map<std::string, double, std::less<>> out;
  const nlohmann::json given =
      s.value("priorities", "map", "goals' value by task type when not all can be met (the application's by default)");
  if (given.is_null()) return out;
  if (!given.is_object()) throw SettingError(s.part(), "priorities", "priorities: expected a map of task types");
  for (const auto& [key, value] : given.items()) {
    const std::string type = app::type_named(key);
    if (app.find(type) == nullptr)
      throw SettingError(s.part(), "priorities",
                         fmt::format("priorities: the application {} has no task type '{}'", app.name, key));
    if (!value.is_number())
      throw SettingError(s.part(), "priorities",
                         fmt::format("priorities: {}: expected a number (higher is kept first)", key));
    out[type] = value.get<double>();
  }
  return out;
}

}  // namespace

PlanMotivation::PlanMotivation(const WorldModel& world, Settings& s, const planner::EngineRegistry* engines)
    : world_(world),
      app_(world.application),
      period_(seconds(s.number("period", 1.0, {0.01, 3600}, "seconds between its ticks"))),
      enabled_(s.flag("enabled", false, "Plan on at the start (requests switch it on and off later)")),
      speeds_{.average = s.number("speed", 0.4, {0.01, 10}, "m/s: the average speed plans assume")},
      constants_(app::constants_with(app_, s)) {
  // Every setting is read, and so declared, before anything depends on
  // the application having a planning model.
  speeds_.top =
      s.number("top_speed", 0.5, {0.01, 10}, "m/s: a goal is given up only when not even this speed reaches it");
  speeds_.leg_overhead =
      s.number("leg_overhead", 1.0, {0, 1000}, "metres added to every leg, so that plans go straight");
  measure_speed_ = s.flag("measure_speed", false,
                          "plan with the speed the robot makes on the plan's moves once 20 m are measured, "
                          "times speed_margin (at most top_speed times speed_margin); off: always speed");
  speed_margin_ = s.number("speed_margin", 0.9, {0.5, 1}, "share of the measured speed plans assume");
  auto priorities = priorities_of(app_, s);
  const planner::PlannerChoice choice{
      s.text("engine", "builtin", "builtin, external (with command), a preset (popf, optic, lpg-td, tfd) or remote"),
      s.text("command", "", "an external planner's command, with {domain}, {problem} and {plan}"),
      s.optional_number("separation", {0.001, 0.01},
                        "an external planner's gap between dependent happenings, seconds")};
  const reactive::EngineOptions options = engine_options(s);
  stand_still_limit_ = s.number("stand_still", stand_still_limit_, {1, 86400},
                                "seconds still away from every task before a plan counts as stalled");
  if (!app_.planning) {
    if (enabled_)
      throw std::invalid_argument(
          fmt::format("Plan: the application {} ({}) has no planning model", app_.name, app_.file.string()));
    return;
  }
  goal_maker_ = std::make_unique<app::GoalMaker>(app_, constants_, std::move(priorities));
  try {
    planner_ = engines != nullptr ? engines->make(choice) : planner::make_planner(choice);
  } catch (const std::invalid_argument& e) {
    throw SettingError(s.part(), "engine", fmt::format("{}: {}", s.part(), e.what()));
  }
  engine_ = std::make_unique<reactive::ReactiveEngine>(app_.planning->domain, *planner_, options);
}

PlanMotivation::~PlanMotivation() = default;

int PlanMotivation::calls() const { return engine_ ? engine_->calls() : 0; }
int PlanMotivation::failures() const { return engine_ ? engine_->failures() : 0; }

std::vector<reactive::EngineNotice> PlanMotivation::take_notices() { return std::exchange(notices_, {}); }

reactive::State PlanMotivation::state_now(const MotivationContext& c) const {
  const Vec2 robot = c.percepts().pose().position;
  const double now = to_seconds(c.now());
  // Near the place of a task it carries out (jostled out of its radius, or
  // not quite in), the robot is there for the task (wanted_goals' `held`):
  // so it is for the plan, or a Guard under way would need a move first
  // and not fit the rest of its period.
  for (const Task& t : planned_tasks(c.workspace())) {
    if (t.status != TaskStatus::Active) continue;
    const auto place = world_.next_location(t);
    if (place && world_.is_near(*place, robot) && !world_.is_at(*place, robot))
      return states_->at(*place, now, c.percepts().battery);
  }
  return states_->now(now, robot, c.percepts().battery);
}

std::optional<std::string> PlanMotivation::unplannable_place(const Task& task) const {
  for (const auto& [name, value] : task.params) {
    const auto* w = std::get_if<WaypointRef>(&value);
    if (w == nullptr || world_.places.find(w->name) != nullptr) continue;
    if (w->name == tasks::kDock && app_.planning && app_.planning->dock_is_place) continue;
    return w->name;
  }
  return std::nullopt;
}

std::vector<Task> PlanMotivation::planned_tasks(const TaskWorkspace& dtw) const {
  std::vector<Task> out;
  for (const app::TaskType& type : app_.types) {
    if (!type.planning) continue;
    for (Task& t : open_tasks(dtw, type.info.name))
      if (!unplannable_place(t) && !given_up_.contains(t.id)) out.push_back(std::move(t));
  }
  return out;
}

void PlanMotivation::note_unplannable(const TaskWorkspace& dtw, double now) {
  for (const app::TaskType& type : app_.types) {
    if (!type.planning) continue;
    for (const Task& t : open_tasks(dtw, type.info.name)) {
      const auto place = unplannable_place(t);
      if (!place || !unplannable_noted_.insert(t.id).second) continue;
      const auto* request = t.params.get<std::string>("request");
      notices_.push_back({now, "goal_unplannable", request != nullptr ? *request : std::string{},
                          fmt::format("{} is left to Select Task: {} is no place of the planning model of {}",
                                      request != nullptr ? *request : t.type, *place, app_.name)});
    }
  }
}

const std::vector<TaskId>* PlanMotivation::tasks_of(const std::string& goal) const {
  if (const auto it = tasks_of_goal_.find(goal); it != tasks_of_goal_.end()) return &it->second;
  if (const auto it = tasks_of_member_.find(goal); it != tasks_of_member_.end()) return &it->second;
  return nullptr;
}

std::optional<Task> PlanMotivation::open_task_of(const TaskWorkspace& dtw, const std::string& goal) const {
  const std::vector<TaskId>* tasks = tasks_of(goal);
  if (tasks == nullptr) return std::nullopt;
  for (const TaskId id : *tasks)
    if (auto t = dtw.find(id); t && t->is_open()) return t;
  return std::nullopt;
}

void PlanMotivation::note_preemption(const MotivationContext& c, double now) {
  // A plan that was taking the robot to the dock anyway was not overruled:
  // Survive only got there first.
  const reactive::PlannedAction* planned = engine_ ? engine_->current() : nullptr;
  const auto a = current_action();
  if (planned == nullptr || !a || a->place == nav::kDockName) return;
  ++preemptions_;
  notices_.push_back({now, "plan_preempted", "",
                      fmt::format("Survive's recharge preempts the plan at {} (battery {:.2f}): the plan let the "
                                  "battery down to what the trip to the dock needs",
                                  planned->describe(), c.percepts().battery)});
}

std::optional<app::RobotAction> PlanMotivation::current_action() const {
  const reactive::PlannedAction* a = engine_->current();
  if (a == nullptr) return std::nullopt;
  return app::read_action(*app_.planning, *a);
}

bool PlanMotivation::at_a_task(const MotivationContext& c) const {
  const Vec2 robot = c.percepts().pose().position;
  const auto near = [&](const std::string& place) { return world_.is_near(place, robot); };
  if (const auto a = current_action(); a && near(a->place)) return true;
  for (const Task& t : c.workspace().query({.open_only = true})) {
    if (!world_.is_high_level(t.type)) continue;
    const auto place = world_.next_location(t);
    if (place && near(*place)) return true;
  }
  return false;
}

void PlanMotivation::watch_stand_still(const MotivationContext& c, const reactive::State& now) {
  const Vec2 robot = c.percepts().pose().position;
  constexpr double kStill = 0.25;  // metres: less than this is standing still
  if (engine_->current() == nullptr || distance(robot, still_at_) > kStill || at_a_task(c)) {
    still_at_ = robot;
    still_since_ = c.now();
    return;
  }
  const double still = to_seconds(c.now() - still_since_);
  if (still < stand_still_limit_) return;
  engine_->stall(fmt::format("the robot stood still for {:.0f} s away from every task", still), now.time);
  still_since_ = c.now();
}

void PlanMotivation::track_move(const reactive::State& now) {
  const reactive::PlannedAction* planned = engine_->current();
  const auto a = current_action();
  if (!measure_speed_ || planned == nullptr || !a || !a->is_move()) return;
  speed_estimate_.moving(fmt::format("{}@{}", planned->describe(), planned->start), now.time,
                         planned->duration * speeds_.average);
}

void PlanMotivation::adopt_measured_drain(const reactive::State& now) {
  const auto measured = drain_estimate_.per_metre();
  if (!measured || !app_.planning->measured_drain) return;
  const std::string& name = *app_.planning->measured_drain;
  const double in_use = constants_.at(name);
  constexpr double kWorthReplanning = 0.05;  // a relative change smaller than this keeps the plan
  if (std::abs(*measured - in_use) <= kWorthReplanning * in_use) return;
  constants_[name] = *measured;
  states_->set_constant(name, *measured);
  engine_->replan(fmt::format("the battery drains {:.4f} a metre, not {:.4f}", *measured, in_use), now);
}

void PlanMotivation::arrived(const reactive::State& now) {
  adopt_measured_drain(now);
  if (!measure_speed_) return;
  speed_estimate_.arrived(now.time);
  const auto measured = speed_estimate_.speed();
  if (!measured) return;
  // Below the top speed by the same margin: plans keep the slack that the
  // retry at the top speed and late arrivals need.
  const double top = speeds_.top.value_or(*measured) * speed_margin_;
  const double wanted = std::clamp(*measured * speed_margin_, 0.05, std::max(0.05, top));
  constexpr double kWorthReplanning = 0.05;  // a relative change smaller than this keeps the plan
  if (std::abs(wanted - speeds_.average) <= kWorthReplanning * speeds_.average) return;
  speeds_.average = wanted;
  states_->set_average_speed(wanted);
  engine_->replan(fmt::format("the robot makes {:.2f} m/s on its moves: plans assume {:.2f}", *measured, wanted), now);
}

void PlanMotivation::follow_progress(MotivationContext& c, const reactive::State& now) {
  const auto a = current_action();
  if (!a) return;
  const TaskWorkspace& dtw = c.workspace();
  if (a->is_move()) {
    if (world_.is_at(a->place, c.percepts().pose().position)) {
      engine_->action_completed(now);
      arrived(now);
      return;
    }
    if (proceed_) {
      const auto mine = dtw.find(proceed_);
      if (mine && mine->status == TaskStatus::Failed) {
        proceed_ = {};
        engine_->action_failed(now);
      }
    }
    return;
  }
  if (a->meaning->role == app::ActionMeaning::Role::Stay) {
    // Stood still for its planned duration, counted from the robot's
    // arrival when it came late (a replanned stay ends when its plan says).
    const reactive::PlannedAction& planned = *engine_->current();
    if (rest_ && now.time >= std::max(planned.end(), rest_since_ + planned.duration)) engine_->action_completed(now);
    return;
  }
  const std::string& goal = engine_->current()->goal;
  const std::vector<TaskId>* members = tasks_of(goal);
  if (members == nullptr) return;
  const auto first = dtw.find(members->front());
  if (!first) return;
  if (a->meaning->until) {
    // Done when its task has passed the stage (or ended).
    const app::TaskType* type = app_.find(first->type);
    const app::Stage* until = type != nullptr ? type->stage(*a->meaning->until) : nullptr;
    const app::Stage* at = type != nullptr ? app::current_stage(*type, *first) : nullptr;
    if (!first->is_open() ||
        (until != nullptr && at != nullptr && app::stage_index(*type, *at) > app::stage_index(*type, *until)))
      engine_->action_completed(now);
    return;
  }
  // Done when the tasks it stands for have all ended: kept if any was.
  bool all_closed = true;
  bool any_kept = false;
  for (const TaskId id : *members) {
    const auto t = dtw.find(id);
    if (t && t->is_open()) all_closed = false;
    if (t && t->status == TaskStatus::Succeeded) any_kept = true;
  }
  if (!all_closed) return;
  if (any_kept) {
    engine_->action_completed(now);
  } else {
    engine_->action_failed(now);
  }
}

std::vector<app::TaskGoal> PlanMotivation::wanted_goals(const MotivationContext& c, double now) const {
  const Vec2 robot = c.percepts().pose().position;
  const auto held = [&](const Task& t, const std::string& place) {
    return t.status == TaskStatus::Active && world_.is_near(place, robot);
  };
  const auto taken = [&](std::string_view name) { return world_.places.find(name) != nullptr; };
  return goal_maker_->goals(planned_tasks(c.workspace()), now, held, taken);
}

void PlanMotivation::refresh_goals(std::vector<app::TaskGoal>& wanted) {
  for (app::TaskGoal& g : wanted) {
    const auto known = goals_.find(g.goal.id);
    // New goals, and goals that now stand for other tasks, are news for
    // the engine: sync_goals tells it after the current action's progress.
    if (known == goals_.end() || tasks_of_goal_[g.goal.id] != g.tasks) continue;
    const reactive::ProblemPart& was = known->second.part;
    if (was.facts == g.goal.part.facts && was.retracted == g.goal.part.retracted &&
        was.fluents == g.goal.part.fluents && known->second.deadline == g.goal.deadline && same_times(was, g.goal.part))
      continue;
    // What it adds to the problem moved on (a stage done, the robot holding
    // it): the plan stands, and the next call plans from there.
    known->second = g.goal;
    engine_->update_goal(g.goal);
  }
}

void PlanMotivation::sync_goals(MotivationContext& c, std::vector<app::TaskGoal> wanted, const reactive::State& now) {
  const TaskWorkspace& dtw = c.workspace();
  // Goals whose tasks have all ended, or that another goal now stands for
  // (a Guard combined with one requested after it): forgotten here first,
  // and told to the engine after the goals that replace them, so that it
  // never stands without goals in between.
  std::vector<std::pair<std::string, bool>> ended;  // with whether achieved
  for (auto it = tasks_of_goal_.begin(); it != tasks_of_goal_.end();) {
    if (std::ranges::any_of(wanted, [&](const app::TaskGoal& g) { return g.goal.id == it->first; })) {
      ++it;
      continue;
    }
    bool done = false;
    for (const TaskId t : it->second)
      if (const auto task = dtw.find(t); task && task->status == TaskStatus::Succeeded) done = true;
    ended.emplace_back(it->first, done);
    if (const auto g = goals_.find(it->first); g != goals_.end())
      for (const reactive::Goal& m : g->second.members) tasks_of_member_.erase(m.id);
    goals_.erase(it->first);
    it = tasks_of_goal_.erase(it);
  }
  for (app::TaskGoal& g : wanted) {
    if (goals_.contains(g.goal.id) && tasks_of_goal_[g.goal.id] == g.tasks) continue;
    tasks_of_goal_[g.goal.id] = g.tasks;
    for (std::size_t k = 0; k < g.goal.members.size() && k < g.tasks.size(); ++k)
      tasks_of_member_[g.goal.members[k].id] = {g.tasks[k]};
    goals_[g.goal.id] = g.goal;
    engine_->new_goal(std::move(g.goal), now);
  }
  for (const auto& [id, done] : ended)
    engine_->cancelled_goal(id, now, done ? "achieved" : "withdrawn");  // no longer a goal either way
}

void PlanMotivation::apply_cancellations(MotivationContext& c) {
  auto notices = engine_->take_notices();
  for (const auto& n : notices) {
    if (n.kind != "goal_cancelled") continue;
    const std::vector<TaskId>* tasks = tasks_of(n.goal);
    if (tasks == nullptr) continue;
    give_up(c, *tasks);
    // A member ended: its combination is made again, without it, at the next tick.
    tasks_of_member_.erase(n.goal);
    if (tasks_of_goal_.erase(n.goal) > 0) goals_.erase(n.goal);
  }
  notices_.insert(notices_.end(), notices.begin(), notices.end());
}

void PlanMotivation::give_up(MotivationContext& c, const std::vector<TaskId>& tasks) {
  // Not cancelled: planner off, Select Task would still go there late, and
  // a task done late is done. Plan discourages it while its own plan runs
  // (discourage_set_aside) and lets it go when it stands back.
  for (const TaskId t : tasks)
    if (const auto task = c.workspace().find(t); task && task->is_open()) given_up_.insert(t);
}

void PlanMotivation::withdraw(MotivationContext& c) {
  if (proceed_) finish(c.workspace(), proceed_, TaskStatus::Cancelled);
  if (rest_) finish(c.workspace(), rest_, TaskStatus::Cancelled);
  proceed_ = {};
  rest_ = {};
  for (const TaskId t : discouraged_) {
    if (const auto task = c.workspace().find(t); task && task->is_open()) c.recommend(t, Recommendation::Neutral);
  }
  discouraged_.clear();
  release_set_aside(c);
}

void PlanMotivation::release_set_aside(MotivationContext& c) {
  for (const auto& [t, why] : set_aside_) {
    if (const auto task = c.workspace().find(t); task && task->is_open())
      c.recommend(t, Recommendation::Neutral, "Plan stands back");
  }
  set_aside_.clear();
}

void PlanMotivation::end_missed_periods(MotivationContext& c, double now) {
  const Vec2 robot = c.percepts().pose().position;
  std::vector<std::string> missed;
  for (const auto& [goal, why] : engine_->suspended()) {
    const std::vector<TaskId>* tasks = tasks_of(goal);
    if (tasks == nullptr) continue;
    for (const TaskId id : *tasks) {
      const auto t = c.workspace().find(id);
      const app::TaskType* type = t ? app_.find(t->type) : nullptr;
      if (type == nullptr || !type->period || !t->is_open()) continue;
      const auto* start = t->params.get<TimePoint>(type->period->start);
      const auto place = world_.next_location(*t);
      if (start == nullptr || now < to_seconds(*start) || (place && world_.is_near(*place, robot))) continue;
      missed.push_back(goal);
    }
  }
  for (const std::string& goal : missed) {
    const std::vector<TaskId>* tasks = tasks_of(goal);
    if (tasks == nullptr) continue;
    give_up(c, *tasks);
    notices_.push_back({now, "goal_cancelled", goal,
                        fmt::format("goal {} cancelled: it can no longer be met: its period began with the robot "
                                    "away while it was set aside",
                                    goal)});
  }
}

void PlanMotivation::discourage_set_aside(MotivationContext& c) {
  std::map<TaskId, std::string> wanted;
  for (const auto& [goal, why] : engine_->suspended())
    if (const std::vector<TaskId>* tasks = tasks_of(goal))
      for (const TaskId t : *tasks) wanted[t] = fmt::format("set aside by the planner: {}", why);
  // Below the plan: done late when the planner stands back, as with it off.
  for (const TaskId t : given_up_)
    wanted[t] = "given up by the planner: it can no longer be met; left to the others when the plan is done";
  TaskWorkspace& dtw = c.workspace();
  for (const auto& [t, why] : set_aside_) {
    if (wanted.contains(t)) continue;
    if (const auto task = dtw.find(t); task && task->is_open())
      c.recommend(t, Recommendation::Neutral, "taken up again by the planner");
  }
  for (const auto& [t, why] : wanted) {
    const auto task = dtw.find(t);
    if (!task || !task->is_open()) continue;
    const auto before = set_aside_.find(t);
    if (before == set_aside_.end() || before->second != why) c.recommend(t, Recommendation::Discourage, why);
  }
  set_aside_ = std::move(wanted);
}

void PlanMotivation::express(MotivationContext& c) {
  TaskWorkspace& dtw = c.workspace();
  const auto a = current_action();
  if (!a) {
    withdraw(c);
    return;
  }
  discourage_set_aside(c);
  const std::string& goal = engine_->current()->goal;
  // The task the action's primitive task goes under: the first still open
  // of those its goal stands for (a closed task takes no children).
  const auto parent = [&] {
    if (a->meaning->role == app::ActionMeaning::Role::Stay) return TaskId{};  // the robot's own
    const auto t = open_task_of(dtw, goal);
    return t ? t->id : TaskId{};
  };
  const auto still_open = [&](TaskId& t) {
    if (!t) return false;
    const auto task = dtw.find(t);
    if (task && task->is_open()) return true;
    t = {};
    return false;
  };
  const Vec2 robot = c.percepts().pose().position;
  // An action that holds the robot, begun, holds it though Avoid jostle it
  // off the spot; before it begins (waiting for a Guard's period), the
  // robot pushed off the spot goes back onto it, or the period would find
  // it outside the area.
  const bool begun = to_seconds(c.now()) >= engine_->current()->start;
  const auto holding = [&] {
    return a->meaning->hold && still_open(rest_) && begun && world_.is_near(a->place, robot);
  };
  // A move, or an action at a place the robot is not at (pushed aside, or
  // the plan was made a moment ago from elsewhere): go there, never wait.
  if (a->is_move() || (!world_.is_at(a->place, robot) && !holding())) {
    if (still_open(rest_)) finish(dtw, rest_, TaskStatus::Cancelled);
    rest_ = {};
    if (still_open(proceed_) && dtw.find(proceed_)->params.get<WaypointRef>("destination")->name != a->place) {
      finish(dtw, proceed_, TaskStatus::Cancelled);
      proceed_ = {};
    }
    if (!proceed_) {
      proceed_ = c.submit(std::string{tasks::kProceedTo}, {{"destination", WaypointRef{a->place}}}, parent());
      c.recommend(proceed_, Recommendation::Recommend);
    }
  } else {
    if (still_open(proceed_)) finish(dtw, proceed_, TaskStatus::Cancelled);
    proceed_ = {};
    if (a->meaning->hold && !still_open(rest_)) {
      rest_ = c.submit(std::string{tasks::kRest}, {{"area", WaypointRef{a->place}}}, parent());
      rest_since_ = to_seconds(c.now());
      c.recommend(rest_, Recommendation::Recommend);
    }
  }
  // Against the choices that contradict the plan: another source's journey
  // elsewhere, or an early stay (a Guard's period, a desk's opening hours
  // not begun) while the plan says go.
  const SourceId self = c.self();
  for (const Task& t : dtw.query({.type = std::string{tasks::kProceedTo}})) {
    if (!t.is_open() || t.source == self || discouraged_.contains(t.id)) continue;
    if (t.params.get<WaypointRef>("destination")->name == a->place) continue;  // where the plan goes too
    c.recommend(t.id, Recommendation::Discourage);
    discouraged_.insert(t.id);
  }
  if (a->is_move()) {
    for (const Task& t : dtw.query({.type = std::string{tasks::kRest}})) {
      if (!t.is_open() || t.source == self || discouraged_.contains(t.id) || !t.parent) continue;
      const auto parent_task = dtw.find(t.parent);
      const app::TaskType* type = parent_task ? app_.find(parent_task->type) : nullptr;
      if (type == nullptr) continue;
      const auto begins = app::stay_window(*type, *parent_task).opens;
      if (!begins || c.now() >= *begins) continue;  // its stay may begin: stay
      c.recommend(t.id, Recommendation::Discourage);
      discouraged_.insert(t.id);
    }
  }
}

void PlanMotivation::tick(MotivationContext& c) {
  drain_estimate_.update(to_seconds(c.now()), c.percepts().battery, c.percepts().pose().position);
  if (!enabled_ || !engine_) {
    if (!tasks_of_goal_.empty() || proceed_ || rest_) {
      withdraw(c);
      if (engine_) engine_->clear();
      tasks_of_goal_.clear();
      tasks_of_member_.clear();
      goals_.clear();
    }
    return;
  }
  // The state's distances cost a sweep of the map per place: made when the
  // planner first runs (a run may switch it on later, or never).
  if (!states_)
    states_ = std::make_unique<app::PlanningStateMaker>(app_, world_.sweeps, world_.places, speeds_, constants_);
  const reactive::State now = state_now(c);
  if (!open_tasks(c.workspace(), tasks::kRecharge).empty()) {
    if (!suspended_) note_preemption(c, now.time);
    withdraw(c);  // charging beats everything
    suspended_ = true;
    return;
  }
  if (suspended_) {
    suspended_ = false;
    engine_->replan("charged, plan again", now);
  }
  // The goals' parts as they are now, before any event plans with them;
  // the goals added and ended after the progress of the current action.
  note_unplannable(c.workspace(), now.time);
  std::vector<app::TaskGoal> wanted = wanted_goals(c, now.time);
  refresh_goals(wanted);
  track_move(now);
  follow_progress(c, now);
  // The progress may have ended tasks: what is wanted is asked again.
  sync_goals(c, wanted_goals(c, now.time), now);
  // A task moving on to its next stage (a message got without the plan)
  // is worth a new plan when the last one stalled.
  std::map<TaskId, std::string> stages;
  for (const Task& t : planned_tasks(c.workspace()))
    if (const auto* s = t.params.get<std::string>("stage")) stages[t.id] = *s;
  if (engine_->stalled() && stages != stages_) engine_->replan("a task moved on to its next stage", now);
  stages_ = std::move(stages);
  watch_stand_still(c, now);
  if (const auto a = current_action(); a && a->is_move()) {
    const auto to = world_.position_of(a->place);
    const Vec2 robot = c.percepts().pose().position;
    const double eta = to ? distance(*to, robot) / speeds_.average : 0.0;
    // The state where the move ends, with what the goals say now.
    engine_->sensed(now, states_->at(a->place, now.time + std::max(0.0, eta), c.percepts().battery));
  }
  engine_->tick(now);
  apply_cancellations(c);
  end_missed_periods(c, now.time);
  express(c);
}

}  // namespace mba
