#include "net/percept_conversions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "net/fields.hpp"
#include "net/geometry_conversions.hpp"
#include "net/ros_constants.hpp"
#include "net/time_conversions.hpp"

namespace mba::net {
namespace {

constexpr float nan_f = std::numeric_limits<float>::quiet_NaN();

void set_header(ros::Header& header, TimePoint stamp, std::string_view frame_id) {
  header.stamp = to_ros_time(stamp);
  assign(header.frame_id, frame_id);
}

void copy_covariance(double (&to)[36], const std::array<double, 36>& from) { std::copy(from.begin(), from.end(), to); }

}  // namespace

Sample<ros::LaserScan> to_ros_scan(const LaserScan& scan, std::string_view frame_id, double range_min) {
  Sample<ros::LaserScan> msg;
  set_header(msg->header, scan.stamp, frame_id);
  const std::size_t n = scan.ranges.size();
  msg->angle_min = static_cast<float>(scan.angle_min);
  msg->angle_max = static_cast<float>(n == 0 ? scan.angle_min : scan.angle_of(n - 1));
  msg->angle_increment = static_cast<float>(scan.angle_increment);
  msg->range_min = static_cast<float>(range_min);
  msg->range_max = static_cast<float>(scan.range_max);
  std::vector<float> ranges(n);
  for (std::size_t i = 0; i < n; ++i)
    ranges[i] =
        scan.ranges[i] >= scan.range_max ? std::numeric_limits<float>::infinity() : static_cast<float>(scan.ranges[i]);
  assign(msg->ranges, ranges);
  return msg;
}

LaserScan from_ros_scan(const ros::LaserScan& msg) {
  LaserScan scan;
  scan.stamp = from_ros_time(msg.header.stamp);
  scan.angle_min = msg.angle_min;
  scan.angle_increment = msg.angle_increment;
  scan.range_max = msg.range_max;
  const double range_min = msg.range_min;
  for (const float r : elements(msg.ranges)) {
    const double range = r;
    if (std::isnan(range) || range > scan.range_max)
      scan.ranges.push_back(scan.range_max);
    else if (range < range_min)
      scan.ranges.push_back(range_min);
    else
      scan.ranges.push_back(range);
  }
  return scan;
}

Sample<ros::Odometry> to_ros_odometry(const OdometryReading& odometry, std::string_view frame_id,
                                      std::string_view child_frame_id) {
  Sample<ros::Odometry> msg;
  set_header(msg->header, odometry.stamp, frame_id);
  assign(msg->child_frame_id, child_frame_id);
  msg->pose.pose = to_ros_pose(odometry.pose);
  msg->twist.twist = to_ros_twist(odometry.velocity);
  return msg;
}

OdometryReading from_ros_odometry(const ros::Odometry& msg) {
  return {from_ros_time(msg.header.stamp), from_ros_pose(msg.pose.pose), from_ros_twist(msg.twist.twist)};
}

Sample<ros::PoseWithCovarianceStamped> to_ros_pose_estimate(TimePoint stamp, const PoseEstimate& estimate,
                                                            std::string_view frame_id) {
  Sample<ros::PoseWithCovarianceStamped> msg;
  set_header(msg->header, stamp, frame_id);
  msg->pose.pose = to_ros_pose(estimate.pose);
  copy_covariance(msg->pose.covariance, to_ros_covariance(estimate.covariance));
  return msg;
}

PoseEstimate from_ros_pose_estimate(const ros::PoseWithCovarianceStamped& msg) {
  return {from_ros_pose(msg.pose.pose), from_ros_covariance(msg.pose.covariance)};
}

Sample<ros::BatteryState> to_ros_battery(const BatteryReading& battery) {
  Sample<ros::BatteryState> msg;
  set_header(msg->header, battery.stamp, "");
  msg->voltage = msg->temperature = msg->current = msg->charge = msg->capacity = msg->design_capacity = nan_f;
  msg->percentage = static_cast<float>(std::clamp(battery.charge, 0.0, 1.0));
  if (battery.charging)
    msg->power_supply_status = battery.charge >= 1.0 ? ros::battery::status_full : ros::battery::status_charging;
  else
    msg->power_supply_status = ros::battery::status_discharging;
  msg->power_supply_health = ros::battery::health_unknown;
  msg->power_supply_technology = ros::battery::technology_unknown;
  msg->present = true;
  return msg;
}

std::optional<BatteryReading> from_ros_battery(const ros::BatteryState& msg) {
  double charge = msg.percentage;
  if (std::isnan(charge)) {
    if (std::isnan(msg.charge) || std::isnan(msg.capacity) || msg.capacity <= 0.0f) return std::nullopt;
    charge = static_cast<double>(msg.charge) / static_cast<double>(msg.capacity);
  }
  const bool charging =
      msg.power_supply_status == ros::battery::status_charging || msg.power_supply_status == ros::battery::status_full;
  return BatteryReading{from_ros_time(msg.header.stamp), std::clamp(charge, 0.0, 1.0), charging};
}

ros::Clock to_ros_clock(TimePoint now) { return {to_ros_time(now)}; }

TimePoint from_ros_clock(const ros::Clock& clock) { return from_ros_time(clock.clock); }

}  // namespace mba::net
