#include "bridge/network_robot.hpp"

#include "net/geometry_conversions.hpp"
#include "net/percept_conversions.hpp"

namespace mba {

NetworkRobot::NetworkRobot(const net::Participant& participant, const net::TopicNames& names,
                           std::chrono::milliseconds silence)
    : scan_in_(participant, names, net::topics::scan),
      odom_in_(participant, names, net::topics::odom),
      battery_in_(participant, names, net::topics::battery_state),
      clock_in_(participant, names, net::topics::clock),
      command_out_(participant, names, net::topics::cmd_vel),
      silence_(silence) {}

void NetworkRobot::poll() {
  const auto wall = Wall::now();
  // The clock first: a simulator publishes an instant's readings before
  // its clock reaches that instant (sim_node.cpp), and one process's
  // messages arrive in the order they were sent, so the readings of every
  // instant up to the clock read here are there to be taken after it.
  for (const auto& c : clock_in_.take()) {
    const TimePoint source = net::from_ros_clock(*c);
    if (!clock_) {
      clock_ = source;
    } else if (last_source_clock_ && source > *last_source_clock_) {
      *clock_ += source - *last_source_clock_;
    }
    last_source_clock_ = source;
  }
  for (const auto& s : scan_in_.take()) {
    scan_ = net::from_ros_scan(*s);
    last_scan_ = wall;
  }
  for (const auto& o : odom_in_.take()) {
    const net::OdometryReading r = net::from_ros_odometry(*o);
    if (odometry_) distance_ += mba::distance(odometry_->position, r.pose.position);
    odometry_ = r.pose;
    velocity_ = r.velocity;
    last_odom_ = wall;
  }
  for (const auto& b : battery_in_.take()) {
    if (const auto r = net::from_ros_battery(*b)) {
      battery_ = r->charge;
      docked_ = r->charging;
    }
  }
}

bool NetworkRobot::silent() const {
  const auto now = Wall::now();
  return !scan_ || !odometry_ || now - last_scan_ > silence_ || now - last_odom_ > silence_;
}

std::optional<Percepts> NetworkRobot::percepts(TimePoint now) const {
  if (!scan_ || !odometry_) return std::nullopt;
  Percepts p;
  p.stamp = now;
  p.odometry = *odometry_;
  p.velocity = velocity_;
  p.laser = scan_;
  p.laser->stamp = now;
  p.battery = battery_;
  p.docked = docked_;
  return p;
}

void NetworkRobot::command(const MotorCommand& command) { command_out_.write(net::to_ros_twist(command)); }

}  // namespace mba
