#pragma once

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
  // The range along the beam nearest to `angle` (radians, robot frame).
  [[nodiscard]] double range_towards(double angle) const;

 private:
  const LaserScan& scan_;
};

}  // namespace mba::behaviors
