#include "behaviors/avoid.hpp"

#include <algorithm>

#include "behaviors/laser_view.hpp"

namespace mba::behaviors {

Avoid::Avoid(Settings& s)
    : half_width_(
          s.number("half_width", 0.29, {0, 10}, "metres either side of the robot's axis that count as in its way")),
      slow_distance_(s.number("slow_distance", 0.7, {0, 10}, "metres: an obstacle nearer than this slows the robot")),
      stop_distance_(
          s.number("stop_distance", 0.3, {0, 10}, "metres: an obstacle nearer than this stops it and it turns")),
      max_speed_(s.number("max_speed", 0.5, {0.01, 10}, "m/s: its speed with nothing in the way")),
      turn_speed_(s.number("turn_speed", 0.8, {0.01, 10}, "rad/s it turns away at")) {}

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
