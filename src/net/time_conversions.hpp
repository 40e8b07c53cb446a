#pragma once

#include "geometry/mission_time.hpp"
#include "net/ros_messages.hpp"

namespace mba::net {

// builtin_interfaces/Time is {sec, nanosec} with nanosec in [0, 1e9): -1.5 s
// is {-2, 500000000}. MBA's mission time maps onto it one to one (seconds
// since the mission's start, as a simulator's /clock counts); a process
// on the wall clock adds its epoch before converting.

[[nodiscard]] ros::Time to_ros_time(TimePoint t);
// Rounded to MBA's microseconds.
[[nodiscard]] TimePoint from_ros_time(const ros::Time& t);

[[nodiscard]] ros::Time ros_time_from_seconds(double seconds);
[[nodiscard]] double ros_time_seconds(const ros::Time& t);

}  // namespace mba::net
