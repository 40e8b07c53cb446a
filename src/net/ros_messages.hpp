#pragma once

// ROS 2's message types as idlc generates them from src/net/idl (C structs
// named <pkg>_msg_dds__<Type>_), under short C++ names. Strings are char*
// and sequences dds_sequence_<type>: fill them through net/fields.hpp and
// own them through net::Sample, which frees them.
#include "net/idl/builtin_interfaces.h"
#include "net/idl/geometry_msgs.h"
#include "net/idl/nav_msgs.h"
#include "net/idl/rosgraph_msgs.h"
#include "net/idl/sensor_msgs.h"
#include "net/idl/std_msgs.h"
#include "net/message.hpp"

namespace mba::net::ros {

using Time = builtin_interfaces_msg_dds__Time_;
using Header = std_msgs_msg_dds__Header_;
using Vector3 = geometry_msgs_msg_dds__Vector3_;
using Point = geometry_msgs_msg_dds__Point_;
using Quaternion = geometry_msgs_msg_dds__Quaternion_;
using Pose = geometry_msgs_msg_dds__Pose_;
using PoseWithCovariance = geometry_msgs_msg_dds__PoseWithCovariance_;
using PoseWithCovarianceStamped = geometry_msgs_msg_dds__PoseWithCovarianceStamped_;
using Twist = geometry_msgs_msg_dds__Twist_;
using TwistWithCovariance = geometry_msgs_msg_dds__TwistWithCovariance_;
using Odometry = nav_msgs_msg_dds__Odometry_;
using LaserScan = sensor_msgs_msg_dds__LaserScan_;
using BatteryState = sensor_msgs_msg_dds__BatteryState_;
using Clock = rosgraph_msgs_msg_dds__Clock_;

}  // namespace mba::net::ros

namespace mba::net {

template <>
struct MessageDescriptor<ros::Time> {
  static constexpr const dds_topic_descriptor_t* value = &builtin_interfaces_msg_dds__Time__desc;
};
template <>
struct MessageDescriptor<ros::Header> {
  static constexpr const dds_topic_descriptor_t* value = &std_msgs_msg_dds__Header__desc;
};
template <>
struct MessageDescriptor<ros::Vector3> {
  static constexpr const dds_topic_descriptor_t* value = &geometry_msgs_msg_dds__Vector3__desc;
};
template <>
struct MessageDescriptor<ros::Point> {
  static constexpr const dds_topic_descriptor_t* value = &geometry_msgs_msg_dds__Point__desc;
};
template <>
struct MessageDescriptor<ros::Quaternion> {
  static constexpr const dds_topic_descriptor_t* value = &geometry_msgs_msg_dds__Quaternion__desc;
};
template <>
struct MessageDescriptor<ros::Pose> {
  static constexpr const dds_topic_descriptor_t* value = &geometry_msgs_msg_dds__Pose__desc;
};
template <>
struct MessageDescriptor<ros::PoseWithCovariance> {
  static constexpr const dds_topic_descriptor_t* value = &geometry_msgs_msg_dds__PoseWithCovariance__desc;
};
template <>
struct MessageDescriptor<ros::PoseWithCovarianceStamped> {
  static constexpr const dds_topic_descriptor_t* value = &geometry_msgs_msg_dds__PoseWithCovarianceStamped__desc;
};
template <>
struct MessageDescriptor<ros::Twist> {
  static constexpr const dds_topic_descriptor_t* value = &geometry_msgs_msg_dds__Twist__desc;
};
template <>
struct MessageDescriptor<ros::TwistWithCovariance> {
  static constexpr const dds_topic_descriptor_t* value = &geometry_msgs_msg_dds__TwistWithCovariance__desc;
};
template <>
struct MessageDescriptor<ros::Odometry> {
  static constexpr const dds_topic_descriptor_t* value = &nav_msgs_msg_dds__Odometry__desc;
};
template <>
struct MessageDescriptor<ros::LaserScan> {
  static constexpr const dds_topic_descriptor_t* value = &sensor_msgs_msg_dds__LaserScan__desc;
};
template <>
struct MessageDescriptor<ros::BatteryState> {
  static constexpr const dds_topic_descriptor_t* value = &sensor_msgs_msg_dds__BatteryState__desc;
};
template <>
struct MessageDescriptor<ros::Clock> {
  static constexpr const dds_topic_descriptor_t* value = &rosgraph_msgs_msg_dds__Clock__desc;
};

}  // namespace mba::net
