#include "behaviors/laser_view.hpp"

#include <algorithm>
#include <cmath>

namespace mba::behaviors {

Vec2 LaserView::nearest_ahead(double half_width) const {
  Vec2 nearest{scan_.range_max, 0.0};
  for_each_beam(0.0, [&](double r, Vec2 direction) {
    if (!(r < scan_.range_max)) return;
    const Vec2 hit = direction * r;
    if (hit.x > 0.0 && std::abs(hit.y) < half_width && hit.x < nearest.x) nearest = hit;
  });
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

}  // namespace mba::behaviors
