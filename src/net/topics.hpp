#pragma once

#include <string_view>

#include "net/mba_messages.hpp"
#include "net/qos.hpp"
#include "net/ros_messages.hpp"

namespace mba::net {

// A topic MBA knows: its ROS 2 name before remapping, the message type it
// carries (so that readers and writers of it cannot get the type wrong) and
// the QoS its publishers offer, as ROS 2's own nodes do for it.
template <Message T>
struct Topic {
  using message_type = T;
  std::string_view name;
  QosProfile qos;
};

// The robot's topics, as ROS 2 robots and Nav2 name and use them, and MBA's
// own under mba/. Relative names resolve in the namespace (TopicNames);
// /clock is absolute, as rclcpp subscribes to it. docs/ROS2.md lists them.
namespace topics {

inline constexpr Topic<ros::Twist> cmd_vel{"cmd_vel", qos::reliable};
inline constexpr Topic<ros::LaserScan> scan{"scan", qos::sensor_data};
inline constexpr Topic<ros::Odometry> odom{"odom", qos::reliable};
inline constexpr Topic<ros::PoseWithCovarianceStamped> amcl_pose{"amcl_pose", qos::latched};
inline constexpr Topic<ros::BatteryState> battery_state{"battery_state", qos::reliable};
inline constexpr Topic<ros::Clock> clock{"/clock", qos::clock};

// Requests come in bursts from scripts: a deeper history than ROS 2's
// default, bounded all the same.
inline constexpr Topic<msgs::UserRequest> request{"mba/request", {Reliability::Reliable, Durability::Volatile, 100}};
inline constexpr Topic<msgs::RequestAnswer> request_answer{"mba/request_answer",
                                                           {Reliability::Reliable, Durability::Volatile, 100}};
// A run's events come in bursts too (a plan adds many tasks at once).
inline constexpr Topic<msgs::TaskEvent> task_events{"mba/task_events",
                                                    {Reliability::Reliable, Durability::Volatile, 1000}};
inline constexpr Topic<msgs::Decision> decision{"mba/decision", qos::reliable};
inline constexpr Topic<msgs::PlanningRequest> planning_request{"mba/planning_request", qos::reliable};
inline constexpr Topic<msgs::PlanningResult> planning_result{"mba/planning_result", qos::reliable};

}  // namespace topics
}  // namespace mba::net
