#pragma once

#include <cstdint>
#include <functional>
#include <stop_token>
#include <string>

#include "net/participant.hpp"
#include "net/topic_names.hpp"
#include "scenario/scenario_spec.hpp"

namespace mba {

struct SimNodeOptions {
  double rate = 1.0;  // simulated seconds per wall second
  net::TopicNames names;
  // A robot that hears no cmd_vel for this long (simulated seconds) stops,
  // as real bases do when their driver loses the link.
  double command_timeout = 0.5;
  std::function<void(const std::string& line)> on_status;  // what the node says, now and then
};

struct SimNodeResult {
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  long commands = 0;  // cmd_vel messages obeyed
  int watchdog_stops = 0;
  int collisions = 0;
};

// The scenario's simulator alone, as a robot on the network (`mba sim
// --dds`): it publishes scan, odom, battery_state and /clock, obeys
// cmd_vel, with the scenario's people and doors, at `rate` times real
// time, until the scenario's duration or `stop`. Nothing of the decision
// layer runs here: the robot does not know what drives it.
SimNodeResult run_sim_node(const ScenarioSpec& spec, const net::Participant& participant, const SimNodeOptions& options,
                           std::stop_token stop);

}  // namespace mba
