#pragma once

#include <cmath>

#include "core/percepts.hpp"

namespace mba::behaviors {

// What a laser scan says about the space around the robot, in the robot's
// frame (x ahead, y to the left), as the reactive behaviors need it.
class LaserView {
 public:
  explicit LaserView(const LaserScan& scan) : scan_(scan) {}

  // How far the robot can drive straight ahead before a reading falls in
  // the corridor it sweeps (half width `half_width`): the x of the nearest
  // such reading; range_max when there is none.
  [[nodiscard]] double clearance_ahead(double half_width) const { return nearest_ahead(half_width).x; }
  // That nearest reading, in the robot's frame ({range_max, 0} when none).
  [[nodiscard]] Vec2 nearest_ahead(double half_width) const;
  // The mean range over the left half of the scan minus the right half's:
  // positive when there is more room to the left.
  [[nodiscard]] double left_minus_right() const;

  // Calls visit(range, unit direction) for every beam, the directions
  // turned by `heading` (0: the robot's frame). One sine and cosine per
  // scan: the directions come by rotation, beam after beam.
  template <class Visit>
  void for_each_beam(double heading, Visit&& visit) const {
    Vec2 direction{std::cos(heading + scan_.angle_min), std::sin(heading + scan_.angle_min)};
    const double c = std::cos(scan_.angle_increment);
    const double s = std::sin(scan_.angle_increment);
    for (std::size_t i = 0; i < scan_.ranges.size(); ++i) {
      if (i > 0) direction = {c * direction.x - s * direction.y, s * direction.x + c * direction.y};
      visit(scan_.ranges[i], direction);
    }
  }

 private:
  const LaserScan& scan_;
};

}  // namespace mba::behaviors
