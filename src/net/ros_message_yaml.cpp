// to_yaml for ROS 2's messages.
#include <span>

#include "net/fields.hpp"
#include "net/message_yaml.hpp"
#include "net/yaml_text.hpp"

namespace mba::net {
namespace {

void put(YamlText& y, std::string_view key, const ros::Time& t) {
  y.nested(key, [&] {
    y.integer("sec", t.sec);
    y.integer("nanosec", t.nanosec);
  });
}

void put(YamlText& y, std::string_view key, const ros::Header& h) {
  y.nested(key, [&] {
    put(y, "stamp", h.stamp);
    y.text("frame_id", text(h.frame_id));
  });
}

void put_xyz(YamlText& y, std::string_view key, double x, double yy, double z) {
  y.nested(key, [&] {
    y.real("x", x);
    y.real("y", yy);
    y.real("z", z);
  });
}

void put(YamlText& y, std::string_view key, const ros::Pose& p) {
  y.nested(key, [&] {
    put_xyz(y, "position", p.position.x, p.position.y, p.position.z);
    y.nested("orientation", [&] {
      y.real("x", p.orientation.x);
      y.real("y", p.orientation.y);
      y.real("z", p.orientation.z);
      y.real("w", p.orientation.w);
    });
  });
}

void put(YamlText& y, std::string_view key, const ros::Twist& t) {
  y.nested(key, [&] {
    put_xyz(y, "linear", t.linear.x, t.linear.y, t.linear.z);
    put_xyz(y, "angular", t.angular.x, t.angular.y, t.angular.z);
  });
}

}  // namespace

std::string to_yaml(const ros::Twist& msg) {
  YamlText y;
  put_xyz(y, "linear", msg.linear.x, msg.linear.y, msg.linear.z);
  put_xyz(y, "angular", msg.angular.x, msg.angular.y, msg.angular.z);
  return y.str();
}

std::string to_yaml(const ros::LaserScan& msg) {
  YamlText y;
  put(y, "header", msg.header);
  y.real("angle_min", msg.angle_min);
  y.real("angle_max", msg.angle_max);
  y.real("angle_increment", msg.angle_increment);
  y.real("time_increment", msg.time_increment);
  y.real("scan_time", msg.scan_time);
  y.real("range_min", msg.range_min);
  y.real("range_max", msg.range_max);
  y.reals("ranges", elements(msg.ranges));
  y.reals("intensities", elements(msg.intensities));
  return y.str();
}

std::string to_yaml(const ros::Odometry& msg) {
  YamlText y;
  put(y, "header", msg.header);
  y.text("child_frame_id", text(msg.child_frame_id));
  y.nested("pose", [&] {
    put(y, "pose", msg.pose.pose);
    y.reals("covariance", std::span<const double>{msg.pose.covariance});
  });
  y.nested("twist", [&] {
    put(y, "twist", msg.twist.twist);
    y.reals("covariance", std::span<const double>{msg.twist.covariance});
  });
  return y.str();
}

std::string to_yaml(const ros::PoseWithCovarianceStamped& msg) {
  YamlText y;
  put(y, "header", msg.header);
  y.nested("pose", [&] {
    put(y, "pose", msg.pose.pose);
    y.reals("covariance", std::span<const double>{msg.pose.covariance});
  });
  return y.str();
}

std::string to_yaml(const ros::BatteryState& msg) {
  YamlText y;
  put(y, "header", msg.header);
  y.real("voltage", msg.voltage);
  y.real("temperature", msg.temperature);
  y.real("current", msg.current);
  y.real("charge", msg.charge);
  y.real("capacity", msg.capacity);
  y.real("design_capacity", msg.design_capacity);
  y.real("percentage", msg.percentage);
  y.integer("power_supply_status", msg.power_supply_status);
  y.integer("power_supply_health", msg.power_supply_health);
  y.integer("power_supply_technology", msg.power_supply_technology);
  y.boolean("present", msg.present);
  y.reals("cell_voltage", elements(msg.cell_voltage));
  y.reals("cell_temperature", elements(msg.cell_temperature));
  y.text("location", text(msg.location));
  y.text("serial_number", text(msg.serial_number));
  return y.str();
}

std::string to_yaml(const ros::Clock& msg) {
  YamlText y;
  put(y, "clock", msg.clock);
  return y.str();
}

}  // namespace mba::net
