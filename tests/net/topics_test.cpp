// Topic names as ROS 2 puts them on DDS, the QoS of each, and remapping.
#include <gtest/gtest.h>

#include <stdexcept>

#include "net/topic_names.hpp"
#include "net/topics.hpp"

namespace mba::net {
namespace {

template <Message T>
void expect_topic(const Topic<T>& topic, const std::string& dds_name, const std::string& type, const QosProfile& qos) {
  const TopicNames names;
  EXPECT_EQ(names.dds_name(topic.name), dds_name);
  EXPECT_EQ(ros_type_name(type_name<T>()), type);
  EXPECT_EQ(topic.qos, qos) << dds_name << ": " << describe(topic.qos);
}

TEST(Topics, RobotTopicsAreRos2s) {
  expect_topic(topics::cmd_vel, "rt/cmd_vel", "geometry_msgs/msg/Twist", qos::reliable);
  expect_topic(topics::scan, "rt/scan", "sensor_msgs/msg/LaserScan", qos::sensor_data);
  expect_topic(topics::odom, "rt/odom", "nav_msgs/msg/Odometry", qos::reliable);
  expect_topic(topics::amcl_pose, "rt/amcl_pose", "geometry_msgs/msg/PoseWithCovarianceStamped", qos::latched);
  expect_topic(topics::battery_state, "rt/battery_state", "sensor_msgs/msg/BatteryState", qos::reliable);
  expect_topic(topics::clock, "rt/clock", "rosgraph_msgs/msg/Clock", qos::clock);
}

TEST(Topics, MbaTopicsAreUnderMba) {
  const QosProfile deep{Reliability::Reliable, Durability::Volatile, 100};
  expect_topic(topics::request, "rt/mba/request", "mba_msgs/msg/UserRequest", deep);
  expect_topic(topics::request_answer, "rt/mba/request_answer", "mba_msgs/msg/RequestAnswer", deep);
  expect_topic(topics::task_events, "rt/mba/task_events", "mba_msgs/msg/TaskEvent",
               {Reliability::Reliable, Durability::Volatile, 1000});
  expect_topic(topics::decision, "rt/mba/decision", "mba_msgs/msg/Decision", qos::reliable);
  expect_topic(topics::planning_request, "rt/mba/planning_request", "mba_msgs/msg/PlanningRequest", qos::reliable);
  expect_topic(topics::planning_result, "rt/mba/planning_result", "mba_msgs/msg/PlanningResult", qos::reliable);
}

TEST(Topics, ProfilesAreRos2s) {
  // rmw_qos_profile_sensor_data, rmw_qos_profile_default, rclcpp::ClockQoS.
  EXPECT_EQ(describe(qos::sensor_data), "best effort, volatile, keep last 5");
  EXPECT_EQ(describe(qos::reliable), "reliable, volatile, keep last 10");
  EXPECT_EQ(describe(qos::clock), "best effort, volatile, keep last 1");
  EXPECT_EQ(describe(qos::latched), "reliable, transient local, keep last 1");
}

TEST(TopicNames, RemapsAsRos2Does) {
  TopicNames names;
  names.remap("scan:=/robot1/scan");
  names.remap("cmd_vel", "base/cmd_vel");
  EXPECT_EQ(names.ros_name("scan"), "/robot1/scan");
  EXPECT_EQ(names.dds_name("scan"), "rt/robot1/scan");
  EXPECT_EQ(names.dds_name("/scan"), "rt/robot1/scan");  // the rule's FROM resolves too
  EXPECT_EQ(names.dds_name("cmd_vel"), "rt/base/cmd_vel");
  EXPECT_EQ(names.dds_name("odom"), "rt/odom");
}

TEST(TopicNames, FirstMatchingRuleWins) {
  TopicNames names;
  names.remap("scan:=front_scan");
  names.remap("scan:=rear_scan");
  EXPECT_EQ(names.ros_name("scan"), "/front_scan");
}

TEST(TopicNames, NamespaceAppliesToRelativeNamesOnly) {
  TopicNames names;
  names.set_namespace("/robot1");
  names.remap("scan:=laser");
  EXPECT_EQ(names.dds_name("odom"), "rt/robot1/odom");
  EXPECT_EQ(names.dds_name("scan"), "rt/robot1/laser");
  EXPECT_EQ(names.dds_name(topics::clock.name), "rt/clock");
  EXPECT_EQ(names.dds_name("mba/request"), "rt/robot1/mba/request");
}

TEST(TopicNames, RefusesWhatRos2Refuses) {
  TopicNames names;
  EXPECT_THROW(names.remap("scan"), std::invalid_argument);
  EXPECT_THROW(names.remap("scan:="), std::invalid_argument);
  EXPECT_THROW(names.remap("scan:=/robot 1/scan"), std::invalid_argument);
  EXPECT_THROW(names.remap("scan:=/robot1//scan"), std::invalid_argument);
  EXPECT_THROW(names.remap("scan:=/robot1/"), std::invalid_argument);
  EXPECT_THROW(names.remap("scan:=1scan"), std::invalid_argument);
  EXPECT_THROW(names.remap("scan:=~/scan"), std::invalid_argument);
  EXPECT_THROW(names.set_namespace("robot1"), std::invalid_argument);
  EXPECT_THROW((void)names.dds_name(""), std::invalid_argument);
  EXPECT_THROW((void)dds_topic_name("scan"), std::invalid_argument);
  try {
    names.remap("scan:=/robot1/2d");
    FAIL() << "a token starting with a digit was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "remapping target '/robot1/2d': a token starts with a digit");
  }
}

}  // namespace
}  // namespace mba::net
