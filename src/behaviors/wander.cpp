#include "behaviors/wander.hpp"

#include <algorithm>

#include "behaviors/laser_view.hpp"

namespace mba::behaviors {

Wander::Wander(Settings& s)
    : speed_(s.number("speed", 0.3, {0.01, 10}, "m/s forward")),
      max_turn_(s.number("max_turn", 0.6, {0.01, 10}, "rad/s: its sharpest random turn")),
      interval_(seconds(s.number("turn_interval", 4.0, {0.01, 3600}, "seconds between new random headings"))),
      look_ahead_(s.number("look_ahead", 1.5, {0, 100}, "metres ahead it keeps clear, turning towards open space")),
      half_width_(s.number("half_width", 0.4, {0, 10}, "metres either side of its axis it keeps clear")),
      rng_(s.natural("seed", 1, "its random turns' seed (a run gives its own)")) {}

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
