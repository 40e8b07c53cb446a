#pragma once

#include <cstdint>

// The constants of ROS 2's messages that MBA uses. IDL for DDS carries no
// .msg constants, so they are named here, with ROS 2's values.
namespace mba::net::ros::battery {

// sensor_msgs/BatteryState power_supply_status
inline constexpr std::uint8_t status_unknown = 0;
inline constexpr std::uint8_t status_charging = 1;
inline constexpr std::uint8_t status_discharging = 2;
inline constexpr std::uint8_t status_not_charging = 3;
inline constexpr std::uint8_t status_full = 4;

// power_supply_health and power_supply_technology: MBA knows neither.
inline constexpr std::uint8_t health_unknown = 0;
inline constexpr std::uint8_t technology_unknown = 0;

}  // namespace mba::net::ros::battery
