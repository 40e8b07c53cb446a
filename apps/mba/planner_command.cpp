// `mba planner serve`: a planner in a process of its own, answering the
// Plan motivation's calls (`planner: {engine: remote}`) over DDS. It can die
// without taking the robot with it (docs/ROS2.md).
#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "net/dds_error.hpp"
#include "net/planner_server.hpp"
#include "network_options.hpp"
#include "planner/external_planner.hpp"
#include "planner/planner_factory.hpp"
#include "stop_signals.hpp"

namespace mba::cli {
namespace {

struct ServeOptions {
  std::string engine = "builtin";
  std::string command;
  NetworkOptions network;
};

int serve(const ServeOptions& o) {
  const StopSignals stop;  // before DDS starts its threads
  const auto engine = planner::make_planner({o.engine, o.command});
  const auto participant = make_participant(o.network);
  net::PlannerServer server{*participant, *engine, topic_names(o.network)};
  fmt::print(stderr, "mba planner serve: {} on DDS domain {}\n", engine->name(), participant->domain());
  server.serve(stop.token(), [](const net::ServedCall& c) {
    fmt::print("call {}: {} in {:.2f} s: {}\n", c.call_id, c.status, c.seconds, c.summary);
    std::fflush(stdout);  // one line per call, as it happens, also into a pipe
  });
  return 0;
}

}  // namespace

void add_planner_command(CLI::App& app, int& exit_status) {
  CLI::App* group = app.add_subcommand("planner", "The planner as a process of its own (on the network)");
  group->require_subcommand(1);
  auto o = std::make_shared<ServeOptions>();
  CLI::App* cmd = group->add_subcommand("serve", "Answer planning calls (mba/planning_request) until stopped");
  cmd->add_option("--engine", o->engine,
                  fmt::format("The planner: builtin (default), external (with --command) or one of {}",
                              planner::external_preset_names()));
  cmd->add_option("--command", o->command, "An external planner's command, with {domain} and {problem} ({plan})");
  add_network_options(*cmd, o->network);
  cmd->footer(
      "Prints a line per call served. The Plan motivation with `planner: {engine: remote}` sends its calls here; "
      "a call not answered within its time limit is a planner failure, and the robot goes on with Select Task. "
      "Runs until SIGINT or SIGTERM (exit 0); 2 on bad options. docs/ROS2.md describes the messages.");
  cmd->callback([o, &exit_status] {
    try {
      exit_status = serve(*o);
    } catch (const std::invalid_argument& e) {
      fmt::print(stderr, "mba planner serve: {}\n", e.what());
      exit_status = 2;
    } catch (const net::DdsError& e) {
      fmt::print(stderr, "mba planner serve: {}\n", e.what());
      exit_status = 1;
    }
  });
}

}  // namespace mba::cli
