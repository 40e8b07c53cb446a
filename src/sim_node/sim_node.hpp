#pragma once

#include <cstdint>
#include <functional>
#include <stop_token>
#include <string>

#include "net/participant.hpp"
#include "net/topic_names.hpp"
#include "scenario/latency_record.hpp"
#include "scenario/scenario_spec.hpp"

namespace mba {

struct SimNodeOptions {
  double rate = 1.0;  // simulated seconds per wall second
  net::TopicNames names;
  // A robot that hears no cmd_vel for this long (simulated seconds) stops,
  // as real bases do when their driver loses the link.
  double command_timeout = 0.5;
  // Each scan waits for the cmd_vel that answers it (up to
  // `lockstep_timeout` of wall time), instead of keeping to `rate`: the run
  // goes as fast as the decision layer follows, and every command is
  // matched to the scan it answers.
  bool lockstep = false;
  // Time starts once something publishes cmd_vel (a decision layer is
  // there), or after this many seconds of wall time; zero: at once.
  double wait_for_driver = 0.0;
  double lockstep_timeout = 0.5;
  std::function<void(const std::string& line)> on_status;  // what the node says, now and then
};

struct SimNodeResult {
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  long commands = 0;  // cmd_vel messages obeyed
  int watchdog_stops = 0;
  int collisions = 0;
  // Wall time from each scan sent to the first cmd_vel received after it,
  // the decision layer's reaction, across processes.
  LatencyRecord command_latency;
  long unanswered_scans = 0;  // scans no cmd_vel followed before the next scan (or, in lockstep, in time)
};

// The scenario's simulator alone, as a robot on the network (`mba sim
// --dds`): it publishes scan, odom, battery_state and /clock, obeys
// cmd_vel, with the scenario's people and doors, at `rate` times real
// time, until the scenario's duration or `stop`. Nothing of the decision
// layer runs here: the robot does not know what drives it.
SimNodeResult run_sim_node(const ScenarioSpec& spec, const net::Participant& participant, const SimNodeOptions& options,
                           std::stop_token stop);

}  // namespace mba
