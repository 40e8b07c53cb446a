#include "net/geometry_conversions.hpp"

#include <cmath>
#include <cstddef>

#include "geometry/angle.hpp"

namespace mba::net {
namespace {

// Where (x, y, theta) sit among ROS 2's (x, y, z, roll, pitch, yaw).
constexpr std::array<std::size_t, 3> planar_axes{0, 1, 5};

}  // namespace

ros::Quaternion yaw_to_quaternion(double yaw) { return {0.0, 0.0, std::sin(yaw / 2.0), std::cos(yaw / 2.0)}; }

double quaternion_to_yaw(const ros::Quaternion& q) {
  // The z-y-x Euler yaw. Written with w^2 + x^2 - y^2 - z^2 rather than
  // 1 - 2(y^2 + z^2) so that a quaternion that is not of unit length gives
  // the same heading.
  const double siny = 2.0 * (q.w * q.z + q.x * q.y);
  const double cosy = q.w * q.w + q.x * q.x - q.y * q.y - q.z * q.z;
  if (siny == 0.0 && cosy == 0.0) return 0.0;
  return normalize_angle(std::atan2(siny, cosy));
}

ros::Pose to_ros_pose(const Pose2& pose) {
  return {{pose.position.x, pose.position.y, 0.0}, yaw_to_quaternion(pose.theta)};
}

Pose2 from_ros_pose(const ros::Pose& pose) {
  return {{pose.position.x, pose.position.y}, quaternion_to_yaw(pose.orientation)};
}

ros::Twist to_ros_twist(const MotorCommand& velocity) {
  return {{velocity.linear, 0.0, 0.0}, {0.0, 0.0, velocity.angular}};
}

MotorCommand from_ros_twist(const ros::Twist& twist) { return {twist.linear.x, twist.angular.z}; }

std::array<double, 36> to_ros_covariance(const std::array<double, 9>& planar) {
  std::array<double, 36> full{};
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) full[planar_axes[r] * 6 + planar_axes[c]] = planar[r * 3 + c];
  return full;
}

std::array<double, 9> from_ros_covariance(const double (&full)[36]) {
  std::array<double, 9> planar{};
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) planar[r * 3 + c] = full[planar_axes[r] * 6 + planar_axes[c]];
  return planar;
}

}  // namespace mba::net
