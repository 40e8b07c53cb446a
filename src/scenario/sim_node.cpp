#include "scenario/sim_node.hpp"

#include <fmt/format.h>

#include <chrono>
#include <thread>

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
  const nav::WaypointMap places = nav::load_waypoints(spec.waypoints);
  sim::Simulator simulator = make_simulator(spec, places, spec.seed);

  net::Writer scan_out{participant, options.names, net::topics::scan};
  net::Writer odom_out{participant, options.names, net::topics::odom};
  net::Writer battery_out{participant, options.names, net::topics::battery_state};
  net::Writer clock_out{participant, options.names, net::topics::clock};
  net::Reader commands_in{participant, options.names, net::topics::cmd_vel};

  const WallClock wall;
  SimNodeResult result;
  MotorCommand command;
  TimePoint now = mission_start();
  TimePoint last_command = now;
  bool stopped_by_watchdog = true;  // nothing heard yet: standing
  const Duration timeout = seconds(options.command_timeout);
  TimePoint next_sense = now;
  TimePoint next_status = now;
  while (!stop.stop_requested() && now < spec.duration) {
    for (const auto& twist : commands_in.take()) {
      command = net::from_ros_twist(*twist);
      last_command = now;
      stopped_by_watchdog = false;
      ++result.commands;
    }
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
    clock_out.write(net::to_ros_clock(now));
    if (now >= next_sense) {
      next_sense = now + kSensePeriod;
      const Percepts p = sense(simulator, now);
      scan_out.write(net::to_ros_scan(*p.laser));
      odom_out.write(net::to_ros_odometry({now, p.odometry, p.velocity}));
      battery_out.write(net::to_ros_battery({now, p.battery, p.docked}));
    }
    if (options.on_status && now >= next_status) {
      next_status = now + seconds(10.0);
      const Pose2& at = simulator.true_pose();
      options.on_status(fmt::format("{}: at ({:.1f}, {:.1f}), {} commands", format_mm_ss(now), at.position.x,
                                    at.position.y, result.commands));
    }
    // At `rate` times real time: the wall clock catches up with the robot's.
    wall.sleep_until(TimePoint{std::chrono::duration_cast<Duration>((now - mission_start()) / options.rate)});
  }
  result.sim_time_s = to_seconds(now);
  result.wall_time_s = to_seconds(wall.now());
  result.collisions = simulator.robot().collisions();
  return result;
}

}  // namespace mba
