#include "motivations/navigate.hpp"

#include <cmath>

#include "motivations/framework_tasks.hpp"
#include "motivations/task_queries.hpp"
#include "nav/path_smoothing.hpp"

namespace mba {

Navigate::Navigate(const WorldModel& world, Settings& s)
    : world_(world),
      leg_tolerance_(s.number("leg_tolerance", 0.35, {0.01, 10}, "metres: how near a leg's end counts as reached")),
      wall_penalty_(s.number("wall_penalty", 2.0, {0, 100}, "how much paths keep away from walls (0: shortest)")),
      max_replans_(static_cast<int>(s.whole("max_replans", 6, "failed legs before the journey fails"))),
      obstacle_range_(
          s.number("obstacle_range", 4.0, {0, 100}, "metres: what the laser sees nearer is planned around")),
      smoothing_max_cost_(static_cast<float>(
          s.number("smoothing_max_cost", 0.7, {0, 1}, "a smoothed path may cross cells of inflation up to this cost"))),
      period_(seconds(s.number("period", 0.2, {0.01, 3600}, "seconds between its ticks"))) {}

std::optional<std::vector<Vec2>> Navigate::plan(const MotivationContext& c, Vec2 to, bool avoid_seen) {
  const nav::CostMap* costs = &world_.costs;
  std::optional<nav::CostMap> with_obstacles;
  const Pose2& pose = c.percepts().pose();
  if (avoid_seen && c.percepts().laser) {
    // What the laser sees nearby and the map does not know (a person, a
    // closed door) becomes an obstacle for this plan.
    nav::OccupancyGrid grid = world_.costs.grid();
    const LaserScan& scan = *c.percepts().laser;
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      const double r = scan.ranges[i];
      if (!(r < scan.range_max) || r > obstacle_range_) continue;
      const double a = pose.theta + scan.angle_of(i);
      const auto cell = grid.cell_of(pose.position + Vec2{std::cos(a), std::sin(a)} * r);
      if (cell) grid.set(*cell, nav::OccupancyGrid::kOccupied);
    }
    with_obstacles.emplace(grid, world_.costs.options());
    costs = &*with_obstacles;
  }
  const auto find = [&](const nav::CostMap& map) -> std::optional<nav::GridPath> {
    const auto from = map.grid().cell_of(pose.position);
    const auto goal = map.grid().cell_of(to);
    if (!from || !goal) return std::nullopt;
    // The robot, or the goal, may stand a little inside the inflation.
    const auto start = nav::nearest_traversable(map, *from, 1.0);
    const auto end = nav::nearest_traversable(map, *goal, 1.0);
    if (!start || !end) return std::nullopt;
    return nav::find_path(map, *start, *end, {.wall_penalty = wall_penalty_}, search_);
  };
  auto path = find(*costs);
  if (!path && costs != &world_.costs) {
    costs = &world_.costs;  // boxed in by what it sees: plan on the map alone
    path = find(*costs);
  }
  if (!path) return std::nullopt;
  std::vector<Vec2> legs;
  const auto poses = nav::smooth_path(*costs, *path, smoothing_max_cost_);
  for (std::size_t i = 1; i < poses.size(); ++i) legs.push_back(poses[i].position);
  if (legs.empty() || distance(legs.back(), to) > 1e-9) legs.push_back(to);
  return legs;
}

void Navigate::submit_step(MotivationContext& c, TaskId proceed, Journey& j) {
  const bool last = j.next + 1 == j.legs.size();
  const auto destination = c.workspace().find(proceed)->params.get<WaypointRef>("destination")->name;
  const double tolerance = last ? std::min(world_.radius_of(destination), 0.5) * 0.6 : leg_tolerance_;
  j.step = c.submit(std::string{tasks::kGoto}, {{"target", j.legs[j.next]}, {"tolerance", tolerance}}, proceed);
  c.recommend(j.step, Recommendation::Recommend);
}

void Navigate::drop(MotivationContext& c, TaskId proceed) {
  const auto it = journeys_.find(proceed);
  if (it == journeys_.end()) return;
  finish(c.workspace(), it->second.step, TaskStatus::Cancelled);
  journeys_.erase(it);
}

void Navigate::tick(MotivationContext& c) {
  TaskWorkspace& dtw = c.workspace();
  // Journeys whose ProceedTo ended or is no longer wanted stop.
  for (auto it = journeys_.begin(); it != journeys_.end();) {
    const TaskId proceed = it->first;
    ++it;
    if (!is_desired(dtw, proceed)) drop(c, proceed);
  }
  for (const Task& proceed : open_tasks(dtw, tasks::kProceedTo)) {
    if (!is_desired(dtw, proceed.id)) continue;
    const std::string destination = proceed.params.get<WaypointRef>("destination")->name;
    const auto target = world_.position_of(destination);
    if (!target) {
      finish(dtw, proceed.id, TaskStatus::Failed);
      continue;
    }
    auto it = journeys_.find(proceed.id);
    if (it == journeys_.end()) {
      if (world_.is_at(destination, c.percepts().pose().position)) {
        finish(dtw, proceed.id, TaskStatus::Succeeded);
        continue;
      }
      auto legs = plan(c, *target, false);
      if (!legs) {
        finish(dtw, proceed.id, TaskStatus::Failed);
        continue;
      }
      if (proceed.status == TaskStatus::Pending) dtw.set_status(proceed.id, TaskStatus::Active);
      it = journeys_.emplace(proceed.id, Journey{std::move(*legs), 0, {}, 0}).first;
      submit_step(c, proceed.id, it->second);
      continue;
    }
    Journey& j = it->second;
    const auto step = dtw.find(j.step);
    const TaskStatus status = step ? step->status : TaskStatus::Cancelled;
    if (status == TaskStatus::Succeeded) {
      if (++j.next >= j.legs.size()) {
        journeys_.erase(it);
        finish(dtw, proceed.id, TaskStatus::Succeeded);
        continue;
      }
      submit_step(c, proceed.id, j);
    } else if (status == TaskStatus::Failed || status == TaskStatus::Cancelled) {
      ++replans_total_;
      auto legs = ++j.replans <= max_replans_ ? plan(c, *target, true) : std::nullopt;
      if (!legs) {
        journeys_.erase(it);
        finish(dtw, proceed.id, TaskStatus::Failed);
        continue;
      }
      j.legs = std::move(*legs);
      j.next = 0;
      submit_step(c, proceed.id, j);
    }
  }
}

}  // namespace mba
