#include "motivations/plan_motivation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "motivations/paper_tasks.hpp"
#include "motivations/task_queries.hpp"
#include "nav/distance_table.hpp"
#include "pddl/parser.hpp"
#include "planner/planner_factory.hpp"
#include "planner/robot_domain.hpp"

namespace mba {
namespace {

constexpr double kUnreachable = 1e6;  // metres: beyond any window

reactive::EngineOptions engine_options(const PluginConfig& c) {
  reactive::EngineOptions o;
  o.timeout_margin = c.value("timeout_margin", o.timeout_margin);
  o.timeout_slack = c.value("timeout_slack", o.timeout_slack);
  if (c.contains("latency") && c.at("latency").is_string()) {
    if (c.at("latency").get<std::string>() != "measured")
      throw std::invalid_argument("planner latency: expected seconds or \"measured\"");
    o.latency.reset();
  } else {
    o.latency = c.value("latency", 1.0);
  }
  o.time_limit = std::chrono::milliseconds(static_cast<long>(1000.0 * c.value("time_limit", 5.0)));
  o.max_expansions = c.value("max_expansions", o.max_expansions);
  o.threaded = c.value("threaded", false);
  o.anytime = c.value("anytime", true);
  o.top_speed = c.value("top_speed", 0.5);
  return o;
}

}  // namespace

PlanMotivation::PlanMotivation(const WorldModel& world, const PluginConfig& c, const planner::PlannerMaker& others)
    : world_(world),
      distances_(world.costs, world.places.waypoints),
      leg_overhead_(c.value("leg_overhead", 1.0)),
      period_(seconds(c.value("period", 1.0))),
      enabled_(c.value("enabled", false)),
      speed_(c.value("speed", 0.4)),
      guard_early_(c.value("guard_early", 10.0)),
      domain_(pddl::parse_domain(planner::robot_domain_text(), "domains/mba/domain.pddl")),
      planner_(planner::make_planner(
          {c.value("engine", std::string{"builtin"}), c.value("command", std::string{}),
           c.contains("separation") ? std::optional<double>{c.at("separation").get<double>()} : std::nullopt},
          others)) {
  if (c.contains("priorities")) {
    priorities_.guard = c.at("priorities").value("guard", priorities_.guard);
    priorities_.delivery = c.at("priorities").value("delivery", priorities_.delivery);
  }
  // The planner's world model: the waypoints and the shortest-path distance
  // between every pair, the robot's average speed.
  planner::RobotWorld model;
  const nav::DistanceTable table(world.costs, world.places.waypoints);
  model.waypoints = table.names();
  model.distances.assign(table.size(), std::vector<double>(table.size(), 0.0));
  // Each leg costs a little more than its length (the robot slows down at
  // a waypoint), so that a plan goes straight rather than through a
  // waypoint on the way.
  for (std::size_t i = 0; i < table.size(); ++i)
    for (std::size_t j = 0; j < table.size(); ++j) {
      const auto d = table.between(i, j);
      model.distances[i][j] = i == j ? 0.0 : d ? *d + leg_overhead_ : kUnreachable;  // unreachable: beyond any window
    }
  model.speed = speed_;
  model.message_time = c.value("message_seconds", 5.0);
  engine_ = std::make_unique<reactive::ReactiveEngine>(domain_, *planner_, std::move(model), engine_options(c));
  stand_still_limit_ = c.value("stand_still", stand_still_limit_);
}

PlanMotivation::~PlanMotivation() = default;

int PlanMotivation::calls() const { return engine_->calls(); }
int PlanMotivation::failures() const { return engine_->failures(); }

std::vector<reactive::EngineNotice> PlanMotivation::take_notices() { return std::exchange(notices_, {}); }

planner::RobotNow PlanMotivation::robot_now(const MotivationContext& c) const {
  planner::RobotNow now;
  now.time = to_seconds(c.now());
  const Vec2 robot = c.percepts().pose().position;
  for (const auto& w : world_.places.waypoints) {
    if (distance(w.position, robot) <= w.radius) now.at = w.name;
  }
  if (now.at.empty()) {
    // At no waypoint: the pose is a place of its own, as far from each
    // waypoint as the path planner says, so that the plan begins with the
    // move from here and a move under way keeps its progress.
    planner::PoseAsPlace pose;
    for (const auto& d : distances_.from(robot)) pose.distances.push_back(d ? *d + leg_overhead_ : kUnreachable);
    while (world_.places.find(pose.name) != nullptr) pose.name += "_";
    now.at = pose.name;
    now.pose = std::move(pose);
  }
  const TaskWorkspace& dtw = c.workspace();
  // What is under way, from the DTW: the message on board (the first, if
  // the robot has picked up several without the planner), and the Guard
  // the robot holds (its stay begun, its period come).
  for (const Task& t : open_tasks(dtw, tasks::kDeliver)) {
    const auto* stage = t.params.get<std::string>("stage");
    if (stage != nullptr && *stage == tasks::kStageGive && !now.carrying) now.carrying = goal_name(t, 'm');
  }
  for (const Task& t : open_tasks(dtw, tasks::kGuard)) {
    const double start = to_seconds(*t.params.get<TimePoint>("start"));
    const std::string& area = t.params.get<WaypointRef>("area")->name;
    if (t.status == TaskStatus::Active && now.time >= start - guard_early_ && world_.is_near(area, robot) &&
        !now.guarding)
      now.guarding = goal_name(t, 'g');
  }
  return now;
}

bool PlanMotivation::at_a_task(const MotivationContext& c) const {
  const Vec2 robot = c.percepts().pose().position;
  const auto near = [&](const std::string& place) { return world_.is_near(place, robot); };
  const reactive::PlannedAction* a = engine_->current();
  if (a != nullptr && near(a->place)) return true;
  for (std::string_view type : {tasks::kGuard, tasks::kDeliver, tasks::kRecharge}) {
    for (const Task& t : open_tasks(c.workspace(), type)) {
      const auto place = next_location(t);
      if (place && near(*place)) return true;
    }
  }
  return false;
}

void PlanMotivation::watch_stand_still(const MotivationContext& c, const planner::RobotNow& now) {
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

// A goal's name in PDDL: the request's id when it is a plain name that no
// waypoint has, else one made from the task's id.
std::string PlanMotivation::goal_name(const Task& t, char prefix) const {
  const auto* request = t.params.get<std::string>("request");
  const auto plain = [](const std::string& s) {
    return !s.empty() && std::isalpha(static_cast<unsigned char>(s[0])) != 0 && std::ranges::all_of(s, [](char ch) {
      return std::islower(static_cast<unsigned char>(ch)) != 0 || std::isdigit(static_cast<unsigned char>(ch)) != 0 ||
             ch == '-' || ch == '_';
    });
  };
  if (request != nullptr && plain(*request) && *request != "r" && world_.places.find(*request) == nullptr)
    return *request;
  return fmt::format("{}{}", prefix, t.id.value);
}

std::optional<reactive::Goal> PlanMotivation::goal_of(const Task& t) const {
  reactive::Goal g;
  const auto* priority = t.params.get<double>("priority");
  if (t.type == tasks::kDeliver) {
    g.id = goal_name(t, 'm');
    g.priority = priority != nullptr ? *priority : priorities_.delivery;
    g.what =
        planner::DeliveryGoal{g.id, t.params.get<WaypointRef>("from")->name, t.params.get<WaypointRef>("to")->name};
    return g;
  }
  if (t.type == tasks::kGuard) {
    g.id = goal_name(t, 'g');
    g.priority = priority != nullptr ? *priority : priorities_.guard;
    const double start = to_seconds(*t.params.get<TimePoint>("start"));
    const double duration = to_seconds(*t.params.get<Duration>("duration"));
    // On time means there from the start: the Guard may begin a little
    // early, never late, and the Rest motivation holds the robot to its end.
    g.what = planner::GuardGoal{g.id, t.params.get<WaypointRef>("area")->name, start - guard_early_, duration,
                                start + duration};
    return g;
  }
  return std::nullopt;
}

void PlanMotivation::follow_progress(MotivationContext& c, const planner::RobotNow& now) {
  const reactive::PlannedAction* a = engine_->current();
  if (a == nullptr) return;
  const TaskWorkspace& dtw = c.workspace();
  if (a->kind == reactive::ActionKind::Goto) {
    if (world_.is_at(a->place, c.percepts().pose().position)) {
      engine_->action_completed(now);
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
  const auto it = task_of_goal_.find(a->goal);
  const auto task = it == task_of_goal_.end() ? std::nullopt : dtw.find(it->second);
  if (!task) return;
  if (a->kind == reactive::ActionKind::GetMessage) {
    const auto* stage = task->params.get<std::string>("stage");
    if (!task->is_open() || (stage != nullptr && *stage == tasks::kStageGive)) engine_->action_completed(now);
  } else if (a->kind == reactive::ActionKind::Guard) {
    // A Guard standing for several at one place ends when they all have.
    bool all_closed = true;
    bool any_kept = false;
    for (const std::string& g : a->guards) {
      const auto member = task_of_goal_.find(g);
      const auto t = member == task_of_goal_.end() ? std::nullopt : dtw.find(member->second);
      if (t && t->is_open()) all_closed = false;
      if (t && t->status == TaskStatus::Succeeded) any_kept = true;
    }
    if (!all_closed) return;
    if (any_kept || task->status == TaskStatus::Succeeded) {
      engine_->action_completed(now);
    } else {
      engine_->action_failed(now);
    }
  } else if (!task->is_open()) {
    if (task->status == TaskStatus::Succeeded) {
      engine_->action_completed(now);
    } else {
      engine_->action_failed(now);
    }
  }
}

void PlanMotivation::sync_goals(MotivationContext& c, const planner::RobotNow& now) {
  const TaskWorkspace& dtw = c.workspace();
  for (auto it = task_of_goal_.begin(); it != task_of_goal_.end();) {
    const auto task = dtw.find(it->second);
    if (task && task->is_open()) {
      ++it;
      continue;
    }
    const std::string id = it->first;
    it = task_of_goal_.erase(it);
    const bool done = task && task->status == TaskStatus::Succeeded;
    engine_->cancelled_goal(id, now, done ? "achieved" : "withdrawn");  // no longer a goal either way
  }
  for (std::string_view type : {tasks::kGuard, tasks::kDeliver}) {
    for (const Task& t : open_tasks(dtw, type)) {
      auto goal = goal_of(t);
      if (!goal || task_of_goal_.contains(goal->id)) continue;
      task_of_goal_[goal->id] = t.id;
      engine_->new_goal(std::move(*goal), now);
    }
  }
}

void PlanMotivation::apply_cancellations(MotivationContext& c) {
  auto notices = engine_->take_notices();
  for (const auto& n : notices) {
    if (n.kind != "goal_cancelled") continue;
    const auto it = task_of_goal_.find(n.goal);
    if (it == task_of_goal_.end()) continue;
    finish(c.workspace(), it->second, TaskStatus::Cancelled);
    task_of_goal_.erase(it);
  }
  notices_.insert(notices_.end(), notices.begin(), notices.end());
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
}

void PlanMotivation::express(MotivationContext& c) {
  TaskWorkspace& dtw = c.workspace();
  const reactive::PlannedAction* a = engine_->current();
  // The task the action's primitive task goes under: its goal's, or for a
  // Guard standing for several the first still open (a closed task takes
  // no children).
  const auto parent_of = [&](const std::string& goal) {
    std::vector<std::string> candidates{goal};
    if (a != nullptr && a->goal == goal) candidates.insert(candidates.end(), a->guards.begin(), a->guards.end());
    for (const std::string& g : candidates) {
      const auto it = task_of_goal_.find(g);
      if (it == task_of_goal_.end()) continue;
      if (const auto t = dtw.find(it->second); t && t->is_open()) return it->second;
    }
    return TaskId{};
  };
  const auto still_open = [&](TaskId& t) {
    if (!t) return false;
    const auto task = dtw.find(t);
    if (task && task->is_open()) return true;
    t = {};
    return false;
  };
  if (a == nullptr) {
    withdraw(c);
    return;
  }
  // A Guard begun holds the robot though Avoid jostle it off the spot.
  const auto holding_guard = [&] {
    return a->kind == reactive::ActionKind::Guard && still_open(rest_) &&
           world_.is_near(a->place, c.percepts().pose().position);
  };
  // A Goto, or an action at a place the robot is not at (pushed aside, or
  // the plan was made a moment ago from elsewhere): go there, never wait.
  if (a->kind == reactive::ActionKind::Goto ||
      (!world_.is_at(a->place, c.percepts().pose().position) && !holding_guard())) {
    if (still_open(rest_)) finish(dtw, rest_, TaskStatus::Cancelled);
    rest_ = {};
    if (still_open(proceed_) && dtw.find(proceed_)->params.get<WaypointRef>("destination")->name != a->place) {
      finish(dtw, proceed_, TaskStatus::Cancelled);
      proceed_ = {};
    }
    if (!proceed_) {
      proceed_ = c.submit(std::string{tasks::kProceedTo}, {{"destination", WaypointRef{a->place}}}, parent_of(a->goal));
      c.recommend(proceed_, Recommendation::Recommend);
    }
  } else {
    if (still_open(proceed_)) finish(dtw, proceed_, TaskStatus::Cancelled);
    proceed_ = {};
    if (a->kind == reactive::ActionKind::Guard && !still_open(rest_)) {
      rest_ = c.submit(std::string{tasks::kRest}, {{"area", WaypointRef{a->place}}}, parent_of(a->goal));
      c.recommend(rest_, Recommendation::Recommend);
    }
  }
  // Against the choices that contradict the plan: another source's journey
  // elsewhere, or an early stay for a Guard while the plan says go.
  const SourceId self = c.self();
  for (const Task& t : dtw.query({.type = std::string{tasks::kProceedTo}})) {
    if (!t.is_open() || t.source == self || discouraged_.contains(t.id)) continue;
    if (t.params.get<WaypointRef>("destination")->name == a->place) continue;  // where the plan goes too
    c.recommend(t.id, Recommendation::Discourage);
    discouraged_.insert(t.id);
  }
  if (a->kind == reactive::ActionKind::Goto) {
    for (const Task& t : dtw.query({.type = std::string{tasks::kRest}})) {
      if (!t.is_open() || t.source == self || discouraged_.contains(t.id) || !t.parent) continue;
      const auto parent = dtw.find(t.parent);
      if (!parent || parent->type != tasks::kGuard) continue;
      if (c.now() >= *parent->params.get<TimePoint>("start")) continue;  // the Guard has begun: stay
      c.recommend(t.id, Recommendation::Discourage);
      discouraged_.insert(t.id);
    }
  }
}

void PlanMotivation::tick(MotivationContext& c) {
  if (!enabled_) {
    if (!task_of_goal_.empty() || proceed_ || rest_) {
      withdraw(c);
      engine_->clear();
      task_of_goal_.clear();
    }
    return;
  }
  const planner::RobotNow now = robot_now(c);
  if (!open_tasks(c.workspace(), tasks::kRecharge).empty()) {
    withdraw(c);  // charging beats everything
    suspended_ = true;
    return;
  }
  if (suspended_) {
    suspended_ = false;
    engine_->replan("charged, plan again", now);
  }
  follow_progress(c, now);
  sync_goals(c, now);
  if (engine_->stalled() && now.carrying != carrying_) engine_->replan("a message changed hands", now);
  carrying_ = now.carrying;
  watch_stand_still(c, now);
  const reactive::PlannedAction* a = engine_->current();
  if (a != nullptr && a->kind == reactive::ActionKind::Goto) {
    const auto to = world_.position_of(a->place);
    const double eta = to ? distance(*to, c.percepts().pose().position) / speed_ : 0.0;
    engine_->sensed(now, eta);
  }
  engine_->tick(now);
  apply_cancellations(c);
  express(c);
}

}  // namespace mba
