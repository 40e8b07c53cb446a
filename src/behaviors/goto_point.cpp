#include "behaviors/goto_point.hpp"

#include <algorithm>
#include <cmath>

#include "behaviors/laser_view.hpp"
#include "geometry/angle.hpp"

namespace mba::behaviors {

GotoPoint::GotoPoint(Settings& s)
    : max_speed_(s.number("max_speed", 0.5, {0.01, 10}, "m/s: the robot's top speed")),
      max_turn_(s.number("max_turn", 1.2, {0.01, 10}, "rad/s: its fastest turn")),
      turn_gain_(s.number("turn_gain", 2.0, {0, 100}, "rad/s of turn per radian off the heading to the target")),
      default_tolerance_(
          s.number("tolerance", 0.25, {0.01, 10}, "metres: how near the target counts as there, unless the task says")),
      slow_radius_(s.number("slow_radius", 0.6, {0, 10}, "metres from the target where it starts slowing down")),
      stuck_time_(seconds(
          s.number("stuck_seconds", 8.0, {0.1, 3600}, "seconds of little progress after which the Goto fails"))),
      stuck_distance_(
          s.number("stuck_distance", 0.15, {0, 10}, "metres: less progress than this over stuck_seconds is stuck")),
      keep_away_(s.number("keep_away", 0.6, {0, 10}, "metres: walls nearer than this push the heading away")),
      repulsion_(s.number("repulsion", 1.0, {0, 100}, "how strongly near walls push the heading away")) {}

void GotoPoint::activate(const Parameters& params) {
  if (const Vec2* t = params.get<Vec2>("target")) target_ = *t;
  const double* tolerance = params.get<double>("tolerance");
  tolerance_ = tolerance != nullptr ? *tolerance : default_tolerance_;
  fresh_ = true;
}

// The heading to drive: towards the target, bent away from whatever the
// laser sees within `keep_away` (a repulsive field), so that the robot
// keeps off door jambs and corners instead of leaving it all to Avoid.
double GotoPoint::steer(const Percepts& p, Vec2 to_go) const {
  Vec2 want = to_go * (1.0 / to_go.norm());
  if (p.laser && keep_away_ > 0.0) {
    Vec2 push;
    LaserView{*p.laser}.for_each_beam(p.pose().theta, [&](double r, Vec2 direction) {
      if (r < keep_away_) push = push - direction * ((keep_away_ - r) / keep_away_);
    });
    // Scaled by the beam count, so that the push does not depend on the
    // laser's resolution: 20 beams fully blocked weigh as much as the goal.
    if (push.norm() > 0.0) want = want + push * (repulsion_ * 20.0 / static_cast<double>(p.laser->ranges.size()));
  }
  return std::atan2(want.y, want.x);
}

BehaviorOutput GotoPoint::compute(const Percepts& p, TimePoint now) {
  const Pose2& pose = p.pose();
  const Vec2 to_go = target_ - pose.position;
  const double d = to_go.norm();
  if (fresh_) {
    fresh_ = false;
    initial_distance_ = best_distance_ = d;
    best_time_ = now;
  }
  BehaviorOutput out;
  out.result.progress = initial_distance_ > 0.0 ? std::clamp(1.0 - d / initial_distance_, 0.0, 1.0) : 1.0;
  if (d <= tolerance_) {
    out.result = {BehaviorState::Succeeded, 1.0, {}};
    out.command = MotorCommand{0.0, 0.0};
    return out;
  }
  if (d < best_distance_ - stuck_distance_) {
    best_distance_ = d;
    best_time_ = now;
  } else if (now - best_time_ > stuck_time_) {
    out.result = {BehaviorState::Failed, out.result.progress, "no headway: something is in the way"};
    return out;
  }
  const double turn = angle_difference(steer(p, to_go), pose.theta);
  const double facing = std::max(0.0, std::cos(turn));
  const double speed = max_speed_ * facing * facing * std::min(1.0, d / slow_radius_ + 0.2);
  out.command = MotorCommand{std::abs(turn) > 1.0 ? 0.0 : speed, std::clamp(turn_gain_ * turn, -max_turn_, max_turn_)};
  return out;
}

}  // namespace mba::behaviors
