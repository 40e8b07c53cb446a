#include "behaviors/localize.hpp"

namespace mba::behaviors {

namespace {

nav::LocalizerOptions options_from(Settings& s) {
  nav::LocalizerOptions o;
  o.particles = static_cast<int>(s.whole("particles", 200, "how many particles the filter keeps"));
  o.laser.beams = static_cast<int>(s.whole("beams", 30, "laser beams each update weighs the particles with"));
  o.laser.sigma_hit =
      s.number("sigma_hit", 0.1, {0.001, 10}, "metres: the spread of a beam's hit about the map's wall");
  o.update_distance = s.number("update_distance", 0.2, {0, 100}, "metres driven between updates");
  o.update_angle = s.number("update_angle", 0.5, {0, 7}, "radians turned between updates");
  return o;
}

}  // namespace

Localize::Localize(const nav::OccupancyGrid& map, Settings& s)
    : filter_(map, options_from(s), s.natural("seed", 1, "the filter's seed (a run gives its own)")),
      sigma_xy_(
          s.number("initial_sigma_xy", 0.2, {0, 100}, "metres: the spread of the first particles about the start")),
      sigma_theta_(s.number("initial_sigma_theta", 0.1, {0, 7}, "radians: the spread of their headings")) {}

void Localize::activate(const Parameters&) {
  initialized_ = false;
  estimate_.reset();
}

BehaviorOutput Localize::compute(const Percepts& p, TimePoint) {
  if (!initialized_) {
    filter_.initialize(p.odometry, sigma_xy_, sigma_xy_, sigma_theta_);
    initialized_ = true;
  }
  const bool updated = p.laser && filter_.update(p.odometry, {p.laser->angle_min, p.laser->angle_increment,
                                                              p.laser->range_max, p.laser->ranges});
  if (updated || !estimate_) {
    const nav::LocalizationEstimate e = filter_.estimate();
    estimate_ = PoseEstimate{e.pose, e.covariance};
    odometry_at_estimate_ = p.odometry;
  }
  // Between updates the estimate moves with odometry.
  BehaviorOutput out;
  out.pose_estimate = *estimate_;
  out.pose_estimate->pose = estimate_->pose.compose(odometry_at_estimate_.between(p.odometry));
  return out;
}

}  // namespace mba::behaviors
