#pragma once

#include <optional>
#include <string_view>

#include "core/percepts.hpp"
#include "geometry/mission_time.hpp"
#include "geometry/pose.hpp"
#include "net/ros_messages.hpp"
#include "net/sample.hpp"

namespace mba::net {

// The robot's readings between MBA's percept types and ROS 2's messages.
// Stamps are mission time (net/time_conversions.hpp); frame names are
// REP 105's unless given.

// Ranges: MBA writes range_max where a beam hit nothing, ROS 2 (REP 117)
// writes +inf; from ROS 2, +inf, NaN and ranges beyond range_max read as
// range_max (no hit), -inf and ranges below range_min as range_min (too
// close to measure: something is there).
[[nodiscard]] Sample<ros::LaserScan> to_ros_scan(const LaserScan& scan, std::string_view frame_id = "base_scan",
                                                 double range_min = 0.0);
[[nodiscard]] LaserScan from_ros_scan(const ros::LaserScan& scan);

// What a base's odometry reports: its pose in the odometry frame and its
// measured velocity.
struct OdometryReading {
  TimePoint stamp;
  Pose2 pose;
  MotorCommand velocity;
};

[[nodiscard]] Sample<ros::Odometry> to_ros_odometry(const OdometryReading& odometry, std::string_view frame_id = "odom",
                                                    std::string_view child_frame_id = "base_link");
[[nodiscard]] OdometryReading from_ros_odometry(const ros::Odometry& odometry);

// The localizer's estimate, as AMCL publishes it on amcl_pose.
[[nodiscard]] Sample<ros::PoseWithCovarianceStamped> to_ros_pose_estimate(TimePoint stamp, const PoseEstimate& estimate,
                                                                          std::string_view frame_id = "map");
[[nodiscard]] PoseEstimate from_ros_pose_estimate(const ros::PoseWithCovarianceStamped& pose);

// The battery as MBA senses it: the state of charge in [0, 1], and whether
// it is charging (docked).
struct BatteryReading {
  TimePoint stamp;
  double charge = 1.0;
  bool charging = false;
};

// Quantities MBA does not know (voltage, current, temperature, capacities)
// are NaN, as the message says for the unmeasured.
[[nodiscard]] Sample<ros::BatteryState> to_ros_battery(const BatteryReading& battery);
// Empty when the message gives no state of charge: neither percentage nor
// both charge and capacity.
[[nodiscard]] std::optional<BatteryReading> from_ros_battery(const ros::BatteryState& battery);

[[nodiscard]] ros::Clock to_ros_clock(TimePoint now);
[[nodiscard]] TimePoint from_ros_clock(const ros::Clock& clock);

}  // namespace mba::net
