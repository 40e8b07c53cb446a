#pragma once

#include <map>
#include <optional>
#include <vector>

#include "core/motivation.hpp"
#include "core/settings.hpp"
#include "motivations/world_model.hpp"
#include "nav/grid_search.hpp"

namespace mba {

// Navigate (rational): takes the robot to the destination of every
// ProceedTo the sources want pursued. It plans a path on the grid and
// submits the path's legs as Goto tasks, one at a time, recommending the
// current one. When a Goto fails (something in the way) it plans again
// around what the laser sees; when no path is left, the ProceedTo fails.
//
// Settings: leg_tolerance (0.35 m), wall_penalty (2.0), max_replans (6),
// obstacle_range (4 m: laser readings nearer than this count as obstacles
// when replanning), smoothing_max_cost (0.7: how close to walls the path's
// shortcuts may pass, as an inflation cost), period (0.2 s).
class Navigate final : public Motivation {
 public:
  Navigate(const WorldModel& world, Settings& settings);
  SourceKind kind() const override { return SourceKind::Rational; }
  Duration period() const override { return period_; }
  void tick(MotivationContext& context) override;

  [[nodiscard]] int replans() const { return replans_total_; }

 private:
  struct Journey {
    std::vector<Vec2> legs;  // the path's vertices after the start
    std::size_t next = 0;
    TaskId step;  // the current Goto
    int replans = 0;
  };

  // Plans from the robot to the destination; with `avoid_seen`, treating
  // what the laser sees as obstacles.
  [[nodiscard]] std::optional<std::vector<Vec2>> plan(const MotivationContext& c, Vec2 to, bool avoid_seen);
  void submit_step(MotivationContext& c, TaskId proceed, Journey& j);
  void drop(MotivationContext& c, TaskId proceed);

  const WorldModel& world_;
  double leg_tolerance_;
  double wall_penalty_;
  int max_replans_;
  double obstacle_range_;
  float smoothing_max_cost_;
  Duration period_;
  nav::SearchWorkspace search_;
  std::map<TaskId, Journey> journeys_;  // by ProceedTo
  int replans_total_ = 0;
};

}  // namespace mba
