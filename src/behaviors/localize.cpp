#include "behaviors/localize.hpp"

namespace mba::behaviors {

namespace {

nav::LocalizerOptions options_from(const PluginConfig& c) {
  nav::LocalizerOptions o;
  o.particles = c.value("particles", 200);
  o.laser.beams = c.value("beams", 30);
  o.laser.sigma_hit = c.value("sigma_hit", 0.1);
  o.update_distance = c.value("update_distance", 0.2);
  o.update_angle = c.value("update_angle", 0.5);
  return o;
}

}  // namespace

Localize::Localize(const nav::OccupancyGrid& map, const PluginConfig& c)
    : filter_(map, options_from(c), c.value("seed", std::uint64_t{1})),
      sigma_xy_(c.value("initial_sigma_xy", 0.2)),
      sigma_theta_(c.value("initial_sigma_theta", 0.1)) {}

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
