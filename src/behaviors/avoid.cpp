#include "behaviors/avoid.hpp"

#include <algorithm>

#include "behaviors/laser_view.hpp"

namespace mba::behaviors {

Avoid::Avoid(const PluginConfig& c)
    : half_width_(c.value("half_width", 0.29)),
      slow_distance_(c.value("slow_distance", 0.7)),
      stop_distance_(c.value("stop_distance", 0.3)),
      max_speed_(c.value("max_speed", 0.5)),
      turn_speed_(c.value("turn_speed", 0.8)) {}

BehaviorOutput Avoid::compute(const Percepts& p, TimePoint) {
  BehaviorOutput out;
  if (!p.laser || p.velocity.linear < -0.02) return out;  // backing away is not its business
  const LaserView view{*p.laser};
  const Vec2 nearest = view.nearest_ahead(half_width_);
  if (nearest.x >= slow_distance_) return out;
  // Between the two distances it only slows a robot that is moving: one
  // turning on the spot (a disc) hits nothing, and must be let to turn
  // towards its way out of a doorway. Closer than stop_distance it always acts.
  if (nearest.x >= stop_distance_ && p.velocity.linear < 0.05) return out;
  const double share = std::clamp((nearest.x - stop_distance_) / (slow_distance_ - stop_distance_), 0.0, 1.0);
  // Away from the obstacle's side; straight ahead, towards the roomier side.
  const bool left = std::abs(nearest.y) < 0.05 ? view.left_minus_right() >= 0.0 : nearest.y < 0.0;
  out.command = MotorCommand{max_speed_ * share * share, left ? turn_speed_ : -turn_speed_};
  return out;
}

}  // namespace mba::behaviors
