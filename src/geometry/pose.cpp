#include "geometry/pose.hpp"

#include <cmath>

#include "geometry/angle.hpp"

namespace mba {

Vec2 Pose2::transform(Vec2 local) const {
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  return {position.x + c * local.x - s * local.y, position.y + s * local.x + c * local.y};
}

Pose2 Pose2::compose(const Pose2& local) const {
  return {transform(local.position), normalize_angle(theta + local.theta)};
}

Pose2 Pose2::between(const Pose2& other) const {
  const Vec2 d = other.position - position;
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  return {{c * d.x + s * d.y, -s * d.x + c * d.y}, normalize_angle(other.theta - theta)};
}

}  // namespace mba
