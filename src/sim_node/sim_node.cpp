#include "sim_node/sim_node.hpp"

#include <fmt/format.h>

#include <chrono>
#include <optional>

#include "core/clock.hpp"
#include "net/geometry_conversions.hpp"
#include "net/percept_conversions.hpp"
#include "net/reader.hpp"
#include "net/writer.hpp"
#include "scenario/scenario_simulator.hpp"

namespace mba {

namespace {

// The simulator on the network: its readings out on the decision layer's
// instants, cmd_vel in, a watchdog that stops the robot when commands stop.
class SimNode {
 public:
  SimNode(const ScenarioSpec& spec, const net::Participant& participant, const SimNodeOptions& options,
          std::stop_token stop)
      : spec_(spec),
        options_(options),
        stop_(std::move(stop)),
        places_(spec.loaded_waypoints ? *spec.loaded_waypoints : nav::load_waypoints(spec.waypoints)),
        simulator_(make_simulator(spec, places_, spec.seed)),
        scan_out_{participant, options.names, net::topics::scan},
        odom_out_{participant, options.names, net::topics::odom},
        battery_out_{participant, options.names, net::topics::battery_state},
        clock_out_{participant, options.names, net::topics::clock},
        commands_in_{participant, options.names, net::topics::cmd_vel},
        timeout_(seconds(options.command_timeout)) {}

  SimNodeResult run() {
    if (options_.wait_for_driver > 0.0)
      (void)commands_in_.wait_for_writers(
          1, std::chrono::milliseconds{static_cast<long>(1000.0 * options_.wait_for_driver)});
    wall_ = WallClock{};  // the robot's time starts now, not while it waited for a driver
    while (!stop_.stop_requested() && now_ < spec_.duration) {
      watch_commands();
      simulator_.command(command_.linear, command_.angular);
      simulator_.step();
      now_ += kSimStep;
      // An instant's readings go before the clock that reaches it, so that a
      // decision layer following the clock has them when it acts at it.
      if (now_ >= next_sense_) publish_readings();
      clock_out_.write(net::to_ros_clock(now_));
      report_status();
      pace();
    }
    result_.sim_time_s = to_seconds(now_);
    result_.wall_time_s = to_seconds(wall_.now());
    result_.collisions = simulator_.robot().collisions();
    return result_;
  }

 private:
  // No cmd_vel for the timeout: the robot stops until the next one.
  void watch_commands() {
    if (stopped_by_watchdog_ || now_ - last_command_ <= timeout_) return;
    command_ = {};
    stopped_by_watchdog_ = true;
    ++result_.watchdog_stops;
    if (options_.on_status)
      options_.on_status(
          fmt::format("{}: no cmd_vel for {:.1f} s: the robot stops", format_mm_ss(now_), options_.command_timeout));
  }

  void publish_readings() {
    next_sense_ = now_ + kSensePeriod;
    const Percepts p = sense(simulator_, now_);
    scan_out_.write(net::to_ros_scan(*p.laser));
    odom_out_.write(net::to_ros_odometry({now_, p.odometry, p.velocity}));
    battery_out_.write(net::to_ros_battery({now_, p.battery, p.docked}));
    if (scan_sent_) ++result_.unanswered_scans;
    scan_sent_ = wall_.now();
  }

  void report_status() {
    if (!options_.on_status || now_ < next_status_) return;
    next_status_ = now_ + seconds(10.0);
    const Pose2& at = simulator_.true_pose();
    options_.on_status(fmt::format("{}: at ({:.1f}, {:.1f}), {} commands", format_mm_ss(now_), at.position.x,
                                   at.position.y, result_.commands));
  }

  // In lockstep, until the scan is answered; else at `rate` times real
  // time: the wall clock catches up with the robot's.
  void pace() {
    if (options_.lockstep && scan_sent_) {
      wait_for_commands(wall_.now() + seconds(options_.lockstep_timeout));
    } else if (!options_.lockstep) {
      wait_for_commands(TimePoint{std::chrono::duration_cast<Duration>((now_ - mission_start()) / options_.rate)});
    } else {
      take_commands();
    }
  }

  void take_commands() {
    const auto received = commands_in_.take();
    if (received.empty()) return;
    command_ = net::from_ros_twist(*received.back());
    result_.commands += static_cast<long>(received.size());
    last_command_ = now_;
    stopped_by_watchdog_ = false;
    if (scan_sent_) {
      result_.command_latency.add(to_seconds(wall_.now() - *scan_sent_) * 1000.0);
      scan_sent_.reset();
    }
  }

  // Takes cmd_vel as it arrives until `until` (wall), so that its arrival
  // time is measured; in lockstep, until the scan is answered.
  void wait_for_commands(TimePoint until) {
    for (;;) {
      take_commands();
      if (options_.lockstep && !scan_sent_) return;
      const Duration left = until - wall_.now();
      if (left <= Duration::zero() || stop_.stop_requested()) return;
      (void)commands_in_.wait(std::min<Duration>(left, std::chrono::milliseconds(100)));
    }
  }

  const ScenarioSpec& spec_;
  const SimNodeOptions& options_;
  std::stop_token stop_;
  nav::WaypointMap places_;
  sim::Simulator simulator_;
  net::Writer<net::ros::LaserScan> scan_out_;
  net::Writer<net::ros::Odometry> odom_out_;
  net::Writer<net::ros::BatteryState> battery_out_;
  net::Writer<net::ros::Clock> clock_out_;
  net::Reader<net::ros::Twist> commands_in_;
  const Duration timeout_;
  WallClock wall_;
  SimNodeResult result_;
  MotorCommand command_;
  TimePoint now_ = mission_start();
  TimePoint last_command_ = now_;
  bool stopped_by_watchdog_ = true;  // nothing heard yet: standing
  // On the decision layer's instants (multiples of kSensePeriod), as in a
  // run in one process, where its sensors read the simulator at those.
  TimePoint next_sense_ = now_ + kSensePeriod;
  TimePoint next_status_ = now_;
  std::optional<TimePoint> scan_sent_;  // wall time of the scan still unanswered
};

}  // namespace

SimNodeResult run_sim_node(const ScenarioSpec& spec, const net::Participant& participant, const SimNodeOptions& options,
                           std::stop_token stop) {
  if (!(options.rate > 0.0)) throw std::invalid_argument("sim rate: expected a positive factor of real time");
  return SimNode{spec, participant, options, std::move(stop)}.run();
}

}  // namespace mba
