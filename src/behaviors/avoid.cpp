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
  if (!p.laser || p.velocity.linear <= 0.02) return out;
  const LaserView view{*p.laser};
  const double ahead = view.clearance_ahead(half_width_);
  if (ahead >= slow_distance_) return out;
  const double share = std::clamp((ahead - stop_distance_) / (slow_distance_ - stop_distance_), 0.0, 1.0);
  out.command = MotorCommand{max_speed_ * share * share, view.left_minus_right() >= 0.0 ? turn_speed_ : -turn_speed_};
  return out;
}

}  // namespace mba::behaviors
