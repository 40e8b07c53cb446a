// `mba sim SCENARIO --dds`: the simulator alone, as a robot on the network
// that any decision layer (MBA's, or a ROS 2 stack's) can drive.
#include <fmt/format.h>

#include <memory>
#include <stdexcept>

#include "commands.hpp"
#include "io/file_error.hpp"
#include "net/dds_error.hpp"
#include "network_options.hpp"
#include "number_checks.hpp"
#include "scenario/scenario_file.hpp"
#include "sim_node/sim_node.hpp"
#include "stop_signals.hpp"

namespace mba::cli {
namespace {

struct SimCommandOptions {
  std::string scenario;
  bool dds = false;
  double rate = 1.0;
  bool lockstep = false;
  double wait_for_driver = 0.0;
  std::optional<std::uint64_t> seed;
  bool quiet = false;
  NetworkOptions network;
};

int run_sim(const SimCommandOptions& o) {
  if (!o.dds) {
    fmt::print(stderr, "mba sim: --dds is required (to run a scenario with MBA in this process, use mba run)\n");
    return 2;
  }
  const StopSignals stop;  // before DDS starts its threads
  ScenarioSpec spec = load_scenario(o.scenario);
  if (o.seed) spec.seed = *o.seed;
  const auto participant = make_participant(o.network);
  SimNodeOptions options;
  options.rate = o.rate;
  options.lockstep = o.lockstep;
  options.wait_for_driver = o.wait_for_driver;
  options.names = topic_names(o.network);
  if (!o.quiet) options.on_status = [](const std::string& line) { fmt::print(stderr, "mba sim: {}\n", line); };
  fmt::print(stderr, "mba sim: {} on DDS domain {} {}\n", spec.name, participant->domain(),
             o.lockstep ? std::string{"in lockstep with its cmd_vel"} : fmt::format("at {}x real time", o.rate));
  const SimNodeResult r = run_sim_node(spec, *participant, options, stop.token());
  fmt::print("{}: {} simulated in {:.1f} s ({:.1f}x); {} commands obeyed, {} stops for want of one, {} collisions\n",
             spec.name, format_mm_ss(at_seconds(r.sim_time_s)), r.wall_time_s,
             r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0, r.commands, r.watchdog_stops, r.collisions);
  const LatencyRecord& l = r.command_latency;
  fmt::print(
      "scan to cmd_vel: median {:.3f} ms, 99th percentile {:.3f} ms, max {:.3f} ms over {} scans; {} unanswered\n",
      l.quantile(0.5), l.quantile(0.99), l.max(), l.count(), r.unanswered_scans);
  return 0;
}

}  // namespace

void add_sim_command(CLI::App& app, int& exit_status) {
  auto o = std::make_shared<SimCommandOptions>();
  CLI::App* cmd =
      app.add_subcommand("sim", "Run a scenario's simulator alone, as a robot on the network (ROS 2 topics)");
  cmd->add_option("SCENARIO", o->scenario, "A scenario file (YAML): the map, the robot, people and doors")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_flag("--dds", o->dds, "Publish scan, odom, battery_state and /clock, obey cmd_vel (required)");
  cmd->add_option("--rate", o->rate, "Simulated seconds per wall second (default 1)")
      ->check(finite_between(0.001, 1e6));
  cmd->add_flag("--lockstep", o->lockstep,
                "Wait for the cmd_vel that answers each scan (up to 0.5 s) instead of keeping to --rate: as fast as "
                "the decision layer follows");
  cmd->add_option("--wait-for-driver", o->wait_for_driver,
                  "Start time only once something publishes cmd_vel, or after this many seconds (default 0: at once)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", o->seed, "Seed, instead of the scenario's");
  cmd->add_flag("--quiet", o->quiet, "No status lines on stderr");
  add_network_options(*cmd, o->network);
  cmd->footer(
      "Runs until the scenario's duration, SIGINT or SIGTERM. A robot that hears no cmd_vel for 0.5 s "
      "stops. At the end it prints the wall time from each scan to the first cmd_vel after it. docs/ROS2.md lists "
      "the topics.");
  cmd->callback([o, &exit_status] {
    try {
      exit_status = run_sim(*o);
    } catch (const FileError& e) {
      fmt::print(stderr, "mba sim: {}\n", e.what());
      exit_status = 2;
    } catch (const std::invalid_argument& e) {
      fmt::print(stderr, "mba sim: {}\n", e.what());
      exit_status = 2;
    } catch (const net::DdsError& e) {
      fmt::print(stderr, "mba sim: {}\n", e.what());
      exit_status = 1;
    }
  });
}

}  // namespace mba::cli
