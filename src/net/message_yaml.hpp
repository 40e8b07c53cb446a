#pragma once

#include <string>

#include "net/mba_messages.hpp"
#include "net/ros_messages.hpp"

namespace mba::net {

// A message as `ros2 topic echo` prints it, every field in the message's
// order (net/yaml_text.hpp), without the closing "---".
[[nodiscard]] std::string to_yaml(const ros::Twist& msg);
[[nodiscard]] std::string to_yaml(const ros::LaserScan& msg);
[[nodiscard]] std::string to_yaml(const ros::Odometry& msg);
[[nodiscard]] std::string to_yaml(const ros::PoseWithCovarianceStamped& msg);
[[nodiscard]] std::string to_yaml(const ros::BatteryState& msg);
[[nodiscard]] std::string to_yaml(const ros::Clock& msg);

[[nodiscard]] std::string to_yaml(const msgs::UserRequest& msg);
[[nodiscard]] std::string to_yaml(const msgs::RequestAnswer& msg);
[[nodiscard]] std::string to_yaml(const msgs::TaskEvent& msg);
[[nodiscard]] std::string to_yaml(const msgs::Decision& msg);
[[nodiscard]] std::string to_yaml(const msgs::PlanningRequest& msg);
[[nodiscard]] std::string to_yaml(const msgs::PlanningResult& msg);

}  // namespace mba::net
