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

SimNodeResult run_sim_node(const ScenarioSpec& spec, const net::Participant& participant, const SimNodeOptions& options,
                           std::stop_token stop) {
  if (!(options.rate > 0.0)) throw std::invalid_argument("sim rate: expected a positive factor of real time");
  const nav::WaypointMap places = spec.loaded_waypoints ? *spec.loaded_waypoints : nav::load_waypoints(spec.waypoints);
  sim::Simulator simulator = make_simulator(spec, places, spec.seed);

  net::Writer scan_out{participant, options.names, net::topics::scan};
  net::Writer odom_out{participant, options.names, net::topics::odom};
  net::Writer battery_out{participant, options.names, net::topics::battery_state};
  net::Writer clock_out{participant, options.names, net::topics::clock};
  net::Reader commands_in{participant, options.names, net::topics::cmd_vel};

  if (options.wait_for_driver > 0.0)
    (void)commands_in.wait_for_writers(1,
                                       std::chrono::milliseconds{static_cast<long>(1000.0 * options.wait_for_driver)});
  const WallClock wall;
  SimNodeResult result;
  MotorCommand command;
  TimePoint now = mission_start();
  TimePoint last_command = now;
  bool stopped_by_watchdog = true;  // nothing heard yet: standing
  const Duration timeout = seconds(options.command_timeout);
  // On the decision layer's instants (multiples of kSensePeriod), as in a
  // run in one process, where its sensors read the simulator at those.
  TimePoint next_sense = now + kSensePeriod;
  TimePoint next_status = now;
  std::optional<TimePoint> scan_sent;  // wall time of the scan still unanswered
  const auto take_commands = [&] {
    const auto received = commands_in.take();
    if (received.empty()) return;
    command = net::from_ros_twist(*received.back());
    result.commands += static_cast<long>(received.size());
    last_command = now;
    stopped_by_watchdog = false;
    if (scan_sent) {
      result.command_latency.add(to_seconds(wall.now() - *scan_sent) * 1000.0);
      scan_sent.reset();
    }
  };
  // Takes cmd_vel as it arrives until `until` (wall), so that its arrival
  // time is measured; in lockstep, until the scan is answered.
  const auto wait_for_commands = [&](TimePoint until) {
    for (;;) {
      take_commands();
      if (options.lockstep && !scan_sent) return;
      const Duration left = until - wall.now();
      if (left <= Duration::zero() || stop.stop_requested()) return;
      (void)commands_in.wait(std::min<Duration>(left, std::chrono::milliseconds(100)));
    }
  };
  while (!stop.stop_requested() && now < spec.duration) {
    if (!stopped_by_watchdog && now - last_command > timeout) {
      command = {};
      stopped_by_watchdog = true;
      ++result.watchdog_stops;
      if (options.on_status)
        options.on_status(
            fmt::format("{}: no cmd_vel for {:.1f} s: the robot stops", format_mm_ss(now), options.command_timeout));
    }
    simulator.command(command.linear, command.angular);
    simulator.step();
    now += kSimStep;
    // An instant's readings go before the clock that reaches it, so that a
    // decision layer following the clock has them when it acts at it.
    if (now >= next_sense) {
      next_sense = now + kSensePeriod;
      const Percepts p = sense(simulator, now);
      scan_out.write(net::to_ros_scan(*p.laser));
      odom_out.write(net::to_ros_odometry({now, p.odometry, p.velocity}));
      battery_out.write(net::to_ros_battery({now, p.battery, p.docked}));
      if (scan_sent) ++result.unanswered_scans;
      scan_sent = wall.now();
    }
    clock_out.write(net::to_ros_clock(now));
    if (options.on_status && now >= next_status) {
      next_status = now + seconds(10.0);
      const Pose2& at = simulator.true_pose();
      options.on_status(fmt::format("{}: at ({:.1f}, {:.1f}), {} commands", format_mm_ss(now), at.position.x,
                                    at.position.y, result.commands));
    }
    if (options.lockstep && scan_sent) {
      wait_for_commands(wall.now() + seconds(options.lockstep_timeout));
    } else if (!options.lockstep) {
      // At `rate` times real time: the wall clock catches up with the robot's.
      wait_for_commands(TimePoint{std::chrono::duration_cast<Duration>((now - mission_start()) / options.rate)});
    } else {
      take_commands();
    }
  }
  result.sim_time_s = to_seconds(now);
  result.wall_time_s = to_seconds(wall.now());
  result.collisions = simulator.robot().collisions();
  return result;
}

}  // namespace mba
