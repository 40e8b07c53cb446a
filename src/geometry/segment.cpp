#include "geometry/segment.hpp"

#include <algorithm>

namespace mba {

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double length_sq = ab.dot(ab);
  const double u = length_sq > 0.0 ? std::clamp((p - a).dot(ab) / length_sq, 0.0, 1.0) : 0.0;
  return distance(p, a + ab * u);
}

}  // namespace mba
