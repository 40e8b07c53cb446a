#pragma once

#include "core/behavior.hpp"
#include "core/plugin_registry.hpp"
#include "core/settings.hpp"

namespace mba::behaviors {

// Goto: drive to a point (the task's `target`, within its `tolerance` if it
// gives one): turn towards it, drive on when roughly facing it, slow down
// near it. Reports progress as the share of the initial distance covered;
// succeeds there; fails when it has made no headway for a while (something
// is in the way), so that Navigate can plan around it.
//
// While it drives it bends its heading away from what the laser sees
// nearby, so that it keeps off jambs and corners on its own.
//
// Settings: max_speed (0.5 m/s), max_turn (1.2 rad/s), turn_gain (2.0),
// tolerance (0.25 m), slow_radius (0.6 m), stuck_seconds (8), stuck_distance
// (0.15 m), keep_away (0.6 m), repulsion (1.0; 0 turns the bending off).
class GotoPoint final : public Behavior {
 public:
  explicit GotoPoint(Settings& settings);
  void activate(const Parameters& params) override;
  BehaviorOutput compute(const Percepts& percepts, TimePoint now) override;

 private:
  [[nodiscard]] double steer(const Percepts& p, Vec2 to_go) const;

  double max_speed_;
  double max_turn_;
  double turn_gain_;
  double default_tolerance_;
  double slow_radius_;
  Duration stuck_time_;
  double stuck_distance_;
  double keep_away_;
  double repulsion_;

  Vec2 target_;
  double tolerance_ = 0.25;
  bool fresh_ = true;
  double initial_distance_ = 0.0;
  double best_distance_ = 0.0;
  TimePoint best_time_;
};

}  // namespace mba::behaviors
