// `mba run SCENARIO`: a scenario in the simulator, or driving a robot on the
// network (--robot dds), with the paper's trace printed as it goes.
#include <fmt/format.h>
#include <memory>

#include "bridge/network_robot.hpp"
#include "bridge/request_bridge.hpp"
#include "commands.hpp"
#include "io/file_error.hpp"
#include "net/dds_error.hpp"
#include "net/participant_on_demand.hpp"
#include "network_options.hpp"
#include "planner/external_planner.hpp"
#include "scenario/scenario_file.hpp"
#include "scenario/scenario_runner.hpp"
#include "stop_signals.hpp"

namespace mba::cli {

namespace {

struct RunCommandOptions {
  std::string scenario;
  std::string out;
  std::optional<std::uint64_t> seed;
  std::string planner;
  std::string engine;
  bool realtime = false;
  bool quiet = false;
  bool png = false;
  std::string robot = "sim";
  bool wall_clock = false;
  NetworkOptions network;
};

int run(const RunCommandOptions& o) {
  // SIGINT and SIGTERM end the run early, its planner call stopped (an
  // external planner's process and folder too) and its records written.
  // Made first, before DDS or a planner starts a thread.
  const StopSignals stop;
  // Joined when a part needs it: the robot on DDS, or a planner in a
  // process of its own.
  net::ParticipantOnDemand participant{[&o] { return make_participant(o.network); }};
  std::optional<NetworkRobot> network_robot;
  std::optional<RequestBridge> request_bridge;
  ScenarioSpec spec = load_scenario(o.scenario);
  if (!o.engine.empty()) planner_settings(spec)["engine"] = o.engine;
  if (!o.planner.empty()) set_planner(spec, o.planner == "on");
  RunOptions options;
  options.participant = &participant;
  options.topic_names = topic_names(o.network);
  if (o.robot == "dds") {
    network_robot.emplace(participant.get(), options.topic_names);
    options.network_robot = &*network_robot;
    request_bridge.emplace(participant.get(), options.topic_names);
    options.requests = &*request_bridge;
    options.use_sim_time = !o.wall_clock;
    fmt::print(stderr, "mba run: driving the robot on DDS domain {}, on its {}\n", participant.get().domain(),
               o.wall_clock ? "wall clock" : "/clock");
  }
  options.stop = stop.token();
  options.out = o.out.empty() ? std::filesystem::path{"runs"} / spec.name : std::filesystem::path{o.out};
  options.seed = o.seed;
  options.realtime = o.realtime;
  options.png = o.png;
  if (!o.quiet) {
    fmt::print("{}: {}\nTime   Primitive tasks (source/parameters)\n", spec.name, o.scenario);
    options.on_row = [](const std::string& row) {
      fmt::print("{}\n", row);
      std::fflush(stdout);
    };
  }
  const RunResult result = run_scenario(spec, options);
  const auto& s = result.summary;
  int completed = 0;
  for (const auto& t : s["tasks"]) completed += t["status"] == "completed" ? 1 : 0;
  fmt::print("\n{}: {} simulated in {:.2f} s; {} of {} tasks completed; {:.1f} m driven; {} collisions\n", spec.name,
             format_mm_ss(at_seconds(s["sim_time_s"].get<double>())), s["wall_time_s"].get<double>(), completed,
             s["tasks"].size(), s["distance_m"].get<double>(), s["collisions"].get<int>());
  for (const auto& t : s["tasks"]) {
    fmt::print("  {:<10} {:<16} {:<10} on time: {}\n", t["id"].get<std::string>(), t["type"].get<std::string>(),
               t["status"].get<std::string>(),
               t["on_time"].is_null() ? "-" : (t["on_time"].get<bool>() ? "yes" : "no"));
  }
  fmt::print("wrote {0}/trace.txt, events.jsonl, summary.json, map.svg and timeline.svg\n", options.out.string());
  // On a network robot a signal is how a run ends; a simulation stopped by
  // one did not run to its end, and a script must be able to tell.
  if (s["stopped"].get<bool>() && o.robot == "sim") {
    fmt::print(stderr, "mba run: stopped by a signal at {}, before the scenario's end\n",
               format_mm_ss(at_seconds(s["sim_time_s"].get<double>())));
    return 1;
  }
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_status) {
  auto o = std::make_shared<RunCommandOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run a scenario in the simulator and write its trace, events and summary");
  cmd->add_option("SCENARIO", o->scenario, "A scenario file (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Output folder (default runs/<name>)");
  cmd->add_option("--seed", o->seed, "Seed, instead of the scenario's");
  cmd->add_option("--planner", o->planner, "Turn the Plan motivation on or off, instead of the scenario's")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_option("--engine", o->engine,
                  fmt::format("The planner engine instead of the scenario's: builtin, remote (mba planner serve) or "
                              "one of {}",
                              planner::external_preset_names()));
  cmd->add_flag("--realtime", o->realtime, "Pace simulated time to the wall clock");
  cmd->add_flag("--quiet", o->quiet, "Print only the summary, not the trace as it goes");
  cmd->add_flag("--png", o->png, "Write map.png and timeline.png besides the SVG pictures");
  cmd->add_option("--robot", o->robot, "sim (the simulator, in this process) or dds (a robot on the network)")
      ->check(CLI::IsMember({"sim", "dds"}));
  cmd->add_flag("--wall-clock", o->wall_clock,
                "With --robot dds: follow the wall clock instead of the robot's /clock (use_sim_time false)");
  add_network_options(*cmd, o->network);
  cmd->callback([o, &exit_status] {
    try {
      exit_status = run(*o);
    } catch (const FileError& e) {
      fmt::print(stderr, "mba run: {}\n", e.what());
      exit_status = 2;
    } catch (const std::invalid_argument& e) {
      fmt::print(stderr, "mba run: {}\n", e.what());
      exit_status = 2;
    } catch (const net::DdsError& e) {
      fmt::print(stderr, "mba run: {}\n", e.what());
      exit_status = 1;
    }
  });
}

}  // namespace mba::cli
