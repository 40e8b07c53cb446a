// Each message type as it goes on the wire: ROS 2's DDS type name, final
// (plain CDR) extensibility, and the members in ROS 2's order with ROS 2's
// types, read back from the type object Cyclone sends in discovery. The
// expected lists are the .msg files of ros2/common_interfaces and
// ros2/rcl_interfaces, written as ROS 2's generator maps them to IDL.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "net/loopback_config.hpp"
#include "net/mba_messages.hpp"
#include "net/ros_messages.hpp"
#include "test_domains.hpp"
#include "type_layout.hpp"

namespace mba::net {
namespace {

using Members = std::vector<std::string>;

template <Message T>
void expect_layout(std::uint32_t index, const std::string& name, const Members& members) {
  const Participant participant{test_domain::layout_first + index, loopback_config()};
  const test::TypeLayout layout = test::type_layout(participant, *descriptor<T>);
  EXPECT_EQ(type_name<T>(), name);
  EXPECT_EQ(layout.name, name);
  EXPECT_TRUE(layout.final) << name << " must be final: ROS 2 sends plain CDR";
  EXPECT_EQ(layout.members, members);
}

const std::string time_t_ = "builtin_interfaces::msg::dds_::Time_";
const std::string header_t = "std_msgs::msg::dds_::Header_";

TEST(TypeLayout, Time) { expect_layout<ros::Time>(0, time_t_, {"sec: int32", "nanosec: uint32"}); }

TEST(TypeLayout, Header) { expect_layout<ros::Header>(1, header_t, {"stamp: " + time_t_, "frame_id: string"}); }

TEST(TypeLayout, Vector3) {
  expect_layout<ros::Vector3>(2, "geometry_msgs::msg::dds_::Vector3_", {"x: double", "y: double", "z: double"});
}

TEST(TypeLayout, Point) {
  expect_layout<ros::Point>(3, "geometry_msgs::msg::dds_::Point_", {"x: double", "y: double", "z: double"});
}

TEST(TypeLayout, Quaternion) {
  expect_layout<ros::Quaternion>(4, "geometry_msgs::msg::dds_::Quaternion_",
                                 {"x: double", "y: double", "z: double", "w: double"});
}

TEST(TypeLayout, Pose) {
  expect_layout<ros::Pose>(
      5, "geometry_msgs::msg::dds_::Pose_",
      {"position: geometry_msgs::msg::dds_::Point_", "orientation: geometry_msgs::msg::dds_::Quaternion_"});
}

TEST(TypeLayout, PoseWithCovariance) {
  expect_layout<ros::PoseWithCovariance>(6, "geometry_msgs::msg::dds_::PoseWithCovariance_",
                                         {"pose: geometry_msgs::msg::dds_::Pose_", "covariance: double[36]"});
}

TEST(TypeLayout, PoseWithCovarianceStamped) {
  expect_layout<ros::PoseWithCovarianceStamped>(
      7, "geometry_msgs::msg::dds_::PoseWithCovarianceStamped_",
      {"header: " + header_t, "pose: geometry_msgs::msg::dds_::PoseWithCovariance_"});
}

TEST(TypeLayout, Twist) {
  expect_layout<ros::Twist>(
      8, "geometry_msgs::msg::dds_::Twist_",
      {"linear: geometry_msgs::msg::dds_::Vector3_", "angular: geometry_msgs::msg::dds_::Vector3_"});
}

TEST(TypeLayout, TwistWithCovariance) {
  expect_layout<ros::TwistWithCovariance>(9, "geometry_msgs::msg::dds_::TwistWithCovariance_",
                                          {"twist: geometry_msgs::msg::dds_::Twist_", "covariance: double[36]"});
}

TEST(TypeLayout, Odometry) {
  expect_layout<ros::Odometry>(
      10, "nav_msgs::msg::dds_::Odometry_",
      {"header: " + header_t, "child_frame_id: string", "pose: geometry_msgs::msg::dds_::PoseWithCovariance_",
       "twist: geometry_msgs::msg::dds_::TwistWithCovariance_"});
}

TEST(TypeLayout, LaserScan) {
  expect_layout<ros::LaserScan>(
      11, "sensor_msgs::msg::dds_::LaserScan_",
      {"header: " + header_t, "angle_min: float", "angle_max: float", "angle_increment: float", "time_increment: float",
       "scan_time: float", "range_min: float", "range_max: float", "ranges: sequence<float>",
       "intensities: sequence<float>"});
}

TEST(TypeLayout, BatteryState) {
  expect_layout<ros::BatteryState>(
      12, "sensor_msgs::msg::dds_::BatteryState_",
      {"header: " + header_t, "voltage: float", "temperature: float", "current: float", "charge: float",
       "capacity: float", "design_capacity: float", "percentage: float", "power_supply_status: octet",
       "power_supply_health: octet", "power_supply_technology: octet", "present: boolean",
       "cell_voltage: sequence<float>", "cell_temperature: sequence<float>", "location: string",
       "serial_number: string"});
}

TEST(TypeLayout, Clock) { expect_layout<ros::Clock>(13, "rosgraph_msgs::msg::dds_::Clock_", {"clock: " + time_t_}); }

TEST(TypeLayout, UserRequest) {
  expect_layout<msgs::UserRequest>(14, "mba_msgs::msg::dds_::UserRequest_",
                                   {"request_id: string", "kind: string", "priority: double", "target_id: string",
                                    "planner_on: boolean", "task_type: string", "params_json: string"});
}

TEST(TypeLayout, RequestAnswer) {
  expect_layout<msgs::RequestAnswer>(15, "mba_msgs::msg::dds_::RequestAnswer_",
                                     {"request_id: string", "accepted: boolean", "task_id: uint64", "reason: string"});
}

TEST(TypeLayout, TaskEvent) {
  expect_layout<msgs::TaskEvent>(
      16, "mba_msgs::msg::dds_::TaskEvent_",
      {"stamp: " + time_t_, "seq: uint64", "kind: string", "task_id: uint64", "parent_id: uint64", "type: string",
       "status: string", "source: string", "params_json: string", "recommender: string", "recommendation: int32"});
}

TEST(TypeLayout, Decision) {
  expect_layout<msgs::Decision>(17, "mba_msgs::msg::dds_::Decision_",
                                {"stamp: " + time_t_, "selected: sequence<string>", "activated: sequence<string>",
                                 "exploited: sequence<string>"});
}

TEST(TypeLayout, PlanningRequest) {
  expect_layout<msgs::PlanningRequest>(18, "mba_msgs::msg::dds_::PlanningRequest_",
                                       {"call_id: string", "domain: string", "problem: string", "time_limit: double",
                                        "anytime: boolean", "max_expansions: uint64"});
}

TEST(TypeLayout, PlanningResult) {
  expect_layout<msgs::PlanningResult>(19, "mba_msgs::msg::dds_::PlanningResult_",
                                      {"call_id: string", "status: string", "plan: string", "makespan: double",
                                       "cpu_seconds: double", "message: string", "separation: double"});
}

}  // namespace
}  // namespace mba::net
