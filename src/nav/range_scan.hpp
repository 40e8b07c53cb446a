#pragma once

#include <vector>

#include "geometry/pose.hpp"

namespace mba::nav {

// One sweep of a planar range finder, as the localizer reads it. Beam i
// points at angle_min + i * angle_increment in the sensor's frame.
struct RangeScan {
  double angle_min = 0.0;
  double angle_increment = 0.0;
  double range_max = 0.0;
  std::vector<double> ranges;
};

}  // namespace mba::nav
