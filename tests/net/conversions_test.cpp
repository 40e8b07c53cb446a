// MBA's types to ROS 2's messages and back.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "geometry/angle.hpp"
#include "net/fields.hpp"
#include "net/geometry_conversions.hpp"
#include "net/percept_conversions.hpp"
#include "net/ros_constants.hpp"
#include "net/time_conversions.hpp"

namespace mba::net {
namespace {

constexpr double pi = std::numbers::pi;

TEST(Conversions, YawQuaternionYaw) {
  for (int i = -720; i <= 720; ++i) {
    const double yaw = deg_to_rad(i * 0.5);
    const ros::Quaternion q = yaw_to_quaternion(yaw);
    EXPECT_NEAR(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w, 1.0, 1e-12);
    EXPECT_NEAR(angle_difference(quaternion_to_yaw(q), yaw), 0.0, 1e-12) << "yaw " << yaw;
  }
  EXPECT_DOUBLE_EQ(quaternion_to_yaw(yaw_to_quaternion(pi)), pi);  // (-pi, pi]
}

TEST(Conversions, YawOfAnyQuaternion) {
  EXPECT_DOUBLE_EQ(quaternion_to_yaw({0, 0, 0, 1}), 0.0);
  EXPECT_DOUBLE_EQ(quaternion_to_yaw({0, 0, 0, 0}), 0.0);
  // Not of unit length: the same heading.
  const ros::Quaternion q = yaw_to_quaternion(1.0);
  EXPECT_NEAR(quaternion_to_yaw({0, 0, 3 * q.z, 3 * q.w}), 1.0, 1e-12);
  // Rolled a quarter turn about x: the heading is still straight ahead.
  const double h = std::sqrt(0.5);
  EXPECT_NEAR(std::abs(quaternion_to_yaw({h, 0, 0, h})), 0.0, 1e-12);
}

TEST(Conversions, TimeRoundTrips) {
  for (const std::int64_t us : {0LL, 1LL, 999'999LL, 1'000'000LL, 1'500'000LL, 3'599'999'999LL, -1LL, -1'700'000LL}) {
    const TimePoint t{Duration{us}};
    const ros::Time r = to_ros_time(t);
    EXPECT_LT(r.nanosec, 1'000'000'000U);
    EXPECT_EQ(from_ros_time(r), t) << us;
  }
  // ROS 2's own example: -1.7 s is {sec: -2, nanosec: 3e8}.
  const ros::Time minus = to_ros_time(at_seconds(-1.7));
  EXPECT_EQ(minus.sec, -2);
  EXPECT_EQ(minus.nanosec, 300'000'000U);
  const ros::Time r = ros_time_from_seconds(12.25);
  EXPECT_EQ(r.sec, 12);
  EXPECT_EQ(r.nanosec, 250'000'000U);
  EXPECT_DOUBLE_EQ(ros_time_seconds(r), 12.25);
  EXPECT_DOUBLE_EQ(ros_time_seconds(ros_time_from_seconds(-0.5)), -0.5);
  // Nanoseconds round to MBA's microseconds.
  EXPECT_EQ(from_ros_time({1, 1'499}), TimePoint{Duration{1'000'001}});
  EXPECT_EQ(from_ros_time({1, 1'500}), TimePoint{Duration{1'000'002}});
}

TEST(Conversions, PoseAndTwist) {
  const Pose2 pose{{3.5, -2.0}, 2.0};
  const ros::Pose p = to_ros_pose(pose);
  EXPECT_EQ(p.position.z, 0.0);
  const Pose2 back = from_ros_pose(p);
  EXPECT_EQ(back.position, pose.position);
  EXPECT_NEAR(back.theta, pose.theta, 1e-12);

  const ros::Twist t = to_ros_twist({0.4, -0.3});
  EXPECT_EQ(t.linear.x, 0.4);
  EXPECT_EQ(t.angular.z, -0.3);
  EXPECT_EQ(t.linear.y, 0.0);
  EXPECT_EQ(from_ros_twist(t), (MotorCommand{0.4, -0.3}));
}

TEST(Conversions, PlanarCovarianceSitsOnXYYaw) {
  const std::array<double, 9> planar{1, 2, 3, 4, 5, 6, 7, 8, 9};
  const std::array<double, 36> full = to_ros_covariance(planar);
  EXPECT_EQ(full[0], 1);
  EXPECT_EQ(full[1], 2);
  EXPECT_EQ(full[5], 3);
  EXPECT_EQ(full[6], 4);
  EXPECT_EQ(full[30], 7);
  EXPECT_EQ(full[35], 9);
  EXPECT_EQ(full[14], 0);  // z
  double c[36];
  std::copy(full.begin(), full.end(), c);
  EXPECT_EQ(from_ros_covariance(c), planar);
}

TEST(Conversions, ScanRoundTrip) {
  LaserScan scan;
  scan.stamp = at_seconds(42.5);
  scan.angle_min = -pi / 2;
  scan.angle_increment = pi / 180;
  scan.range_max = 8.0;
  scan.ranges = {0.5, 8.0, 2.25, 8.0};
  const Sample<ros::LaserScan> msg = to_ros_scan(scan, "laser");
  EXPECT_EQ(text(msg->header.frame_id), "laser");
  EXPECT_EQ(msg->header.stamp.sec, 42);
  EXPECT_EQ(msg->header.stamp.nanosec, 500'000'000U);
  ASSERT_EQ(msg->ranges._length, 4U);
  EXPECT_TRUE(std::isinf(msg->ranges._buffer[1]));  // REP 117: no hit is +inf
  EXPECT_FLOAT_EQ(msg->angle_max, static_cast<float>(-pi / 2 + 3 * pi / 180));
  const LaserScan back = from_ros_scan(*msg);
  EXPECT_EQ(back.stamp, scan.stamp);
  EXPECT_NEAR(back.angle_min, scan.angle_min, 1e-6);
  EXPECT_NEAR(back.angle_increment, scan.angle_increment, 1e-8);
  EXPECT_EQ(back.range_max, 8.0);
  EXPECT_EQ(back.ranges, scan.ranges);
}

TEST(Conversions, ScanFromRos2sSpecialRanges) {
  Sample<ros::LaserScan> msg;
  msg->range_min = 0.1f;
  msg->range_max = 5.0f;
  const float inf = std::numeric_limits<float>::infinity();
  assign(msg->ranges, std::vector<float>{inf, -inf, std::numeric_limits<float>::quiet_NaN(), 9.0f, 0.05f, 2.0f});
  const LaserScan scan = from_ros_scan(*msg);
  const double min = 0.1f;
  EXPECT_EQ(scan.ranges, (std::vector<double>{5.0, min, 5.0, 5.0, min, 2.0}));
}

TEST(Conversions, OdometryRoundTrip) {
  const OdometryReading odom{at_seconds(3.0), {{1.0, 2.0}, -0.5}, {0.3, 0.1}};
  const Sample<ros::Odometry> msg = to_ros_odometry(odom);
  EXPECT_EQ(text(msg->header.frame_id), "odom");
  EXPECT_EQ(text(msg->child_frame_id), "base_link");
  const OdometryReading back = from_ros_odometry(*msg);
  EXPECT_EQ(back.stamp, odom.stamp);
  EXPECT_EQ(back.pose.position, odom.pose.position);
  EXPECT_NEAR(back.pose.theta, odom.pose.theta, 1e-12);
  EXPECT_EQ(back.velocity, odom.velocity);
}

TEST(Conversions, PoseEstimateRoundTrip) {
  const PoseEstimate estimate{{{4.0, 5.0}, 1.5}, {0.1, 0.01, 0, 0.01, 0.2, 0, 0, 0, 0.05}};
  const Sample<ros::PoseWithCovarianceStamped> msg = to_ros_pose_estimate(at_seconds(7.0), estimate);
  EXPECT_EQ(text(msg->header.frame_id), "map");
  EXPECT_EQ(msg->pose.covariance[35], 0.05);
  const PoseEstimate back = from_ros_pose_estimate(*msg);
  EXPECT_EQ(back.pose.position, estimate.pose.position);
  EXPECT_NEAR(back.pose.theta, estimate.pose.theta, 1e-12);
  EXPECT_EQ(back.covariance, estimate.covariance);
}

TEST(Conversions, BatteryRoundTrip) {
  const Sample<ros::BatteryState> msg = to_ros_battery({at_seconds(1.0), 0.75, false});
  EXPECT_FLOAT_EQ(msg->percentage, 0.75f);
  EXPECT_TRUE(std::isnan(msg->voltage));
  EXPECT_EQ(msg->power_supply_status, ros::battery::status_discharging);
  EXPECT_TRUE(msg->present);
  const auto back = from_ros_battery(*msg);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->stamp, at_seconds(1.0));
  EXPECT_DOUBLE_EQ(back->charge, 0.75);
  EXPECT_FALSE(back->charging);

  const Sample<ros::BatteryState> full = to_ros_battery({at_seconds(2.0), 1.0, true});
  EXPECT_EQ(full->power_supply_status, ros::battery::status_full);
  EXPECT_TRUE(from_ros_battery(*full)->charging);
}

TEST(Conversions, BatteryFromChargeAndCapacity) {
  Sample<ros::BatteryState> msg;
  msg->percentage = std::numeric_limits<float>::quiet_NaN();
  msg->charge = 1.5f;
  msg->capacity = 6.0f;
  EXPECT_DOUBLE_EQ(from_ros_battery(*msg)->charge, 0.25);
  msg->capacity = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(from_ros_battery(*msg));
}

TEST(Conversions, Clock) {
  const ros::Clock c = to_ros_clock(at_seconds(61.5));
  EXPECT_EQ(c.clock.sec, 61);
  EXPECT_EQ(from_ros_clock(c), at_seconds(61.5));
}

}  // namespace
}  // namespace mba::net
