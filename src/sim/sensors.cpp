#include "sim/sensors.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/angle.hpp"
#include "sim/world.hpp"

namespace mba::sim {

LaserReading Laser::scan(const World& world, const Pose2& robot, TimePoint t, std::mt19937_64& rng) const {
  LaserReading r;
  r.stamp = t;
  r.range_max = config_.range_max;
  r.angle_min = -config_.field_of_view / 2.0;
  r.angle_increment = config_.beams > 1 ? config_.field_of_view / (config_.beams - 1) : 0.0;
  const Pose2 sensor = robot.compose(config_.mount);
  std::normal_distribution<double> noise(0.0, config_.range_sigma);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  r.ranges.reserve(static_cast<std::size_t>(config_.beams));
  // Beam directions by rotating the first one step by step: one sine and
  // cosine per scan instead of one per beam.
  const double first = sensor.theta + r.angle_min;
  Vec2 direction{std::cos(first), std::sin(first)};
  const double c = std::cos(r.angle_increment);
  const double s = std::sin(r.angle_increment);
  for (int i = 0; i < config_.beams; ++i) {
    if (i > 0) direction = {c * direction.x - s * direction.y, s * direction.x + c * direction.y};
    double range = world.cast_ray(sensor.position, direction, config_.range_max, t);
    // Draw both every time, so that the random sequence does not depend on
    // what the beams hit.
    const double n = config_.range_sigma > 0.0 ? noise(rng) : 0.0;
    const bool dropped = unit(rng) < config_.dropout;
    if (dropped) {
      range = config_.range_max;
    } else if (range < config_.range_max) {
      range = std::clamp(range + n, 0.0, config_.range_max);
    }
    r.ranges.push_back(range);
  }
  return r;
}

void Odometry::integrate(const Pose2& motion, std::mt19937_64& rng) {
  std::normal_distribution<double> unit(0.0, 1.0);
  const double trans = motion.position.norm();
  const double rot = motion.theta;
  const double t_err = 1.0 + config_.translation_sigma * unit(rng);
  const double r_err = 1.0 + config_.rotation_sigma * unit(rng);
  const Pose2 measured{motion.position * t_err, rot * r_err + config_.rotation_per_metre * trans};
  pose_ = pose_.compose(measured);
}

void Battery::step(double seconds, double speed_fraction, bool at_dock) {
  const double hours = seconds / 3600.0;
  charging_ = at_dock && speed_fraction < 1e-3;
  const double watts = charging_ ? -config_.charge_w : config_.idle_w + config_.motion_w * speed_fraction;
  level_ = std::clamp(level_ - watts * hours / config_.capacity_wh, 0.0, 1.0);
}

}  // namespace mba::sim
