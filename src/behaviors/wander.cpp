#include "behaviors/wander.hpp"

#include <algorithm>

#include "behaviors/laser_view.hpp"

namespace mba::behaviors {

Wander::Wander(const PluginConfig& c)
    : speed_(c.value("speed", 0.3)),
      max_turn_(c.value("max_turn", 0.6)),
      interval_(seconds(c.value("turn_interval", 4.0))),
      look_ahead_(c.value("look_ahead", 1.5)),
      half_width_(c.value("half_width", 0.4)),
      rng_(c.value("seed", std::uint64_t{1})) {}

BehaviorOutput Wander::compute(const Percepts& p, TimePoint now) {
  if (!started_ || now >= next_change_) {
    started_ = true;
    std::uniform_real_distribution<double> turn(-max_turn_, max_turn_);
    turn_ = turn(rng_);
    next_change_ = now + interval_;
  }
  BehaviorOutput out;
  out.command = MotorCommand{speed_, turn_};
  if (p.laser) {
    const LaserView view{*p.laser};
    const double ahead = view.clearance_ahead(half_width_);
    if (ahead < look_ahead_) {
      const double closeness = 1.0 - ahead / look_ahead_;
      const double away = view.left_minus_right() >= 0.0 ? 1.0 : -1.0;
      out.command = MotorCommand{speed_ * (1.0 - closeness), away * std::max(max_turn_, 1.0) * closeness + turn_ * 0.2};
    }
  }
  return out;
}

}  // namespace mba::behaviors
