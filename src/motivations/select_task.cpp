#include "motivations/select_task.hpp"

#include <algorithm>
#include <limits>

#include "motivations/framework_tasks.hpp"
#include "motivations/task_queries.hpp"

namespace mba {

SelectTask::SelectTask(const WorldModel& world, Settings& s)
    : world_(world), period_(seconds(s.number("period", 1.0, {0.01, 3600}, "seconds between its ticks"))) {}

bool SelectTask::rational_journey_under_way(const MotivationContext& c) const {
  const TaskWorkspace& dtw = c.workspace();
  for (const Task& t : open_tasks(dtw, tasks::kProceedTo)) {
    if (dtw.sources().info(t.source).kind == SourceKind::Rational && is_desired(dtw, t.id)) return true;
  }
  return false;
}

void SelectTask::withdraw(MotivationContext& c) {
  if (proceed_) finish(c.workspace(), proceed_, TaskStatus::Cancelled);
  proceed_ = {};
}

void SelectTask::tick(MotivationContext& c) {
  TaskWorkspace& dtw = c.workspace();
  if (proceed_) {
    const auto mine = dtw.find(proceed_);
    if (!mine || !mine->is_open()) proceed_ = {};
  }
  if (rational_journey_under_way(c)) {
    withdraw(c);
    return;
  }
  const Vec2 robot = c.percepts().pose().position;
  std::vector<Task> candidates = open_tasks(dtw, tasks::kRecharge);
  if (candidates.empty()) {
    for (const app::TaskType& type : world_.application.types) {
      if (type.recipe.empty()) continue;
      for (Task& t : open_tasks(dtw, type.info.name))
        if (is_desired(dtw, t.id)) candidates.push_back(std::move(t));  // not one the planner set aside
    }
  }
  const Task* best = nullptr;
  std::string best_place;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const Task& t : candidates) {
    const auto place = world_.next_location(t);
    const auto at = place ? world_.position_of(*place) : std::nullopt;
    if (!at) continue;
    const double d = distance(*at, robot);
    if (d < best_distance || (d == best_distance && best != nullptr && t.id < best->id)) {
      best = &t;
      best_place = *place;
      best_distance = d;
    }
  }
  if (best == nullptr || world_.is_at(best_place, robot)) {
    withdraw(c);  // nothing to do, or already there
    return;
  }
  if (proceed_) {
    const auto mine = dtw.find(proceed_);
    if (mine->parent == best->id && mine->params.get<WaypointRef>("destination")->name == best_place) return;
    // The way there may lead away first (round a block of offices): the
    // nearest as the crow flies then changes back and forth, and a robot
    // that followed it for ever would never arrive. Turning back to where
    // it just gave up going is the sign: after kTurnsBack of them it keeps
    // to the task it drives to while that one still wants the same place.
    // A few turns are the paper's instinct (Table 1's oscillations).
    const std::string& going = mine->params.get<WaypointRef>("destination")->name;
    const bool still_wanted = std::ranges::any_of(
        candidates, [&](const Task& t) { return t.id == mine->parent && world_.next_location(t) == going; });
    if (still_wanted && turns_back_ >= kTurnsBack) return;
    if (still_wanted && best_place == left_) ++turns_back_;
    left_ = going;
    withdraw(c);
  } else {
    turns_back_ = 0;  // arrived, or set free: a new journey
    left_.clear();
  }
  proceed_ = c.submit(std::string{tasks::kProceedTo}, {{"destination", WaypointRef{best_place}}}, best->id);
  c.recommend(proceed_, Recommendation::Recommend);
}

}  // namespace mba
