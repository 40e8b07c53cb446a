#pragma once

#include <array>

#include "core/percepts.hpp"
#include "geometry/pose.hpp"
#include "net/ros_messages.hpp"

namespace mba::net {

// MBA is planar: a heading (yaw) about the z axis, a position in x and y.
// ROS 2 is three-dimensional; the conversions fill z, roll and pitch with
// zero, and read a yaw from any rotation.

// (0, 0, sin(yaw/2), cos(yaw/2)).
[[nodiscard]] ros::Quaternion yaw_to_quaternion(double yaw);
// The rotation's heading about z, in (-pi, pi]; for any quaternion, unit or
// not (the zero quaternion reads as 0).
[[nodiscard]] double quaternion_to_yaw(const ros::Quaternion& q);

[[nodiscard]] ros::Pose to_ros_pose(const Pose2& pose);
[[nodiscard]] Pose2 from_ros_pose(const ros::Pose& pose);

// A differential-drive velocity: linear.x and angular.z, as cmd_vel carries it.
[[nodiscard]] ros::Twist to_ros_twist(const MotorCommand& velocity);
[[nodiscard]] MotorCommand from_ros_twist(const ros::Twist& twist);

// A planar covariance over (x, y, theta), row-major, in ROS 2's 6x6 over
// (x, y, z, roll, pitch, yaw): rows and columns 0, 1 and 5. The rest is zero.
[[nodiscard]] std::array<double, 36> to_ros_covariance(const std::array<double, 9>& planar);
[[nodiscard]] std::array<double, 9> from_ros_covariance(const double (&full)[36]);

}  // namespace mba::net
