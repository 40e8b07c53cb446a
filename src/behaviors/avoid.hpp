#pragma once

#include "core/behavior.hpp"
#include "core/plugin_registry.hpp"
#include "core/settings.hpp"

namespace mba::behaviors {

// Avoid: keeps the robot from running into things it sees with the laser.
// It acts while something is in the corridor the robot would sweep going
// forwards, closer than `slow_distance` while the robot moves (closer than
// `stop_distance`, always): it slows in proportion, stops `stop_distance`
// short, and turns away from the obstacle's side (towards the roomier side
// when it is dead ahead) until the way ahead is clear. It gives no command otherwise, so that under
// subsumption it takes over only when it must.
//
// Settings: half_width (0.29 m: the robot's radius and a margin),
// slow_distance (0.7 m), stop_distance (0.3 m, both from the laser, so
// including the radius), max_speed (0.5 m/s), turn_speed (0.8 rad/s).
class Avoid final : public Behavior {
 public:
  explicit Avoid(Settings& settings);
  BehaviorOutput compute(const Percepts& percepts, TimePoint now) override;

 private:
  double half_width_;
  double slow_distance_;
  double stop_distance_;
  double max_speed_;
  double turn_speed_;
};

}  // namespace mba::behaviors
