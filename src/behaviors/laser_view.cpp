#include "behaviors/laser_view.hpp"

#include <algorithm>
#include <cmath>

namespace mba::behaviors {

double LaserView::clearance_ahead(double half_width) const {
  double nearest = scan_.range_max;
  for (std::size_t i = 0; i < scan_.ranges.size(); ++i) {
    const double r = scan_.ranges[i];
    if (!(r < scan_.range_max)) continue;
    const double a = scan_.angle_of(i);
    const double x = r * std::cos(a);
    const double y = r * std::sin(a);
    if (x > 0.0 && std::abs(y) < half_width) nearest = std::min(nearest, x);
  }
  return nearest;
}

double LaserView::left_minus_right() const {
  double left = 0.0;
  double right = 0.0;
  int nl = 0;
  int nr = 0;
  for (std::size_t i = 0; i < scan_.ranges.size(); ++i) {
    const double a = scan_.angle_of(i);
    if (a > 0.0) {
      left += scan_.ranges[i];
      ++nl;
    } else if (a < 0.0) {
      right += scan_.ranges[i];
      ++nr;
    }
  }
  return (nl > 0 ? left / nl : 0.0) - (nr > 0 ? right / nr : 0.0);
}

double LaserView::range_towards(double angle) const {
  if (scan_.ranges.empty() || scan_.angle_increment == 0.0) return scan_.range_max;
  const double index = std::round((angle - scan_.angle_min) / scan_.angle_increment);
  if (index < 0.0 || index >= static_cast<double>(scan_.ranges.size())) return scan_.range_max;
  return scan_.ranges[static_cast<std::size_t>(index)];
}

}  // namespace mba::behaviors
