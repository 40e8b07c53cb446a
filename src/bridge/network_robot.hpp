#pragma once

#include <chrono>
#include <optional>

#include "core/percepts.hpp"
#include "net/participant.hpp"
#include "net/reader.hpp"
#include "net/topic_names.hpp"
#include "net/writer.hpp"

namespace mba {

// A robot on the network, as the decision layer drives it: scan, odom and
// battery_state in, cmd_vel out, and its /clock when the run follows it
// (ROS 2's use_sim_time). Silence is measured on the wall clock: a robot
// whose simulator died stops its /clock too.
class NetworkRobot {
 public:
  NetworkRobot(const net::Participant& participant, const net::TopicNames& names,
               std::chrono::milliseconds silence = std::chrono::milliseconds(1000));

  // Takes what has arrived.
  void poll();
  // Waits until the robot's /clock has sent something, or `timeout`: a
  // decision layer following the clock acts the moment it moves.
  void wait_for_clock(std::chrono::nanoseconds timeout) const { (void)clock_in_.wait(timeout); }
  // The robot's time, never going back: a /clock that jumps back (its
  // simulator started again) continues from where it was.
  [[nodiscard]] std::optional<TimePoint> clock() const { return clock_; }
  // No scan or no odometry for `silence`: the robot is not there.
  [[nodiscard]] bool silent() const;
  // The robot's latest readings (stamped `now`); nothing before it has
  // sent both a scan and odometry.
  [[nodiscard]] std::optional<Percepts> percepts(TimePoint now) const;
  void command(const MotorCommand& command);
  // Metres driven, from odometry.
  [[nodiscard]] double distance() const { return distance_; }

 private:
  using Wall = std::chrono::steady_clock;
  net::Reader<net::ros::LaserScan> scan_in_;
  net::Reader<net::ros::Odometry> odom_in_;
  net::Reader<net::ros::BatteryState> battery_in_;
  net::Reader<net::ros::Clock> clock_in_;
  net::Writer<net::ros::Twist> command_out_;
  std::chrono::milliseconds silence_;
  std::optional<LaserScan> scan_;
  std::optional<Pose2> odometry_;
  MotorCommand velocity_;
  double battery_ = 1.0;
  bool docked_ = false;
  std::optional<TimePoint> clock_;
  std::optional<TimePoint> last_source_clock_;
  double distance_ = 0.0;
  Wall::time_point last_scan_{};
  Wall::time_point last_odom_{};
};

}  // namespace mba
