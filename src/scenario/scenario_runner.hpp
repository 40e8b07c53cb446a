#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <stop_token>
#include <string>

#include "core/behavior.hpp"
#include "core/motivation.hpp"
#include "motivations/world_model.hpp"
#include "net/topic_names.hpp"
#include "planner/planner_factory.hpp"
#include "scenario/scenario_spec.hpp"

namespace mba {

class NetworkRobot;
class RequestBridge;
namespace net {
class ParticipantOnDemand;
}

// What a run can make, by name: behaviors, motivations and planner
// engines, in the run's world.
struct RunRegistries {
  BehaviorRegistry& behaviors;
  MotivationRegistry& motivations;
  planner::EngineRegistry& engines;
  const WorldModel& world;
};

struct RunOptions {
  std::filesystem::path out;                           // where trace.txt, events.jsonl and summary.json go
  std::optional<std::uint64_t> seed;                   // overrides the scenario's
  bool realtime = false;                               // pace simulated time to the wall clock
  bool png = false;                                    // map.png and timeline.png besides map.svg and timeline.svg
  std::function<void(const std::string& row)> on_row;  // each trace row as it is written
  // A robot on the network to drive instead of the simulator (`mba run
  // --robot dds`); the run follows its /clock when use_sim_time, else the
  // wall clock, until the scenario's end, its work done, or `stop`.
  NetworkRobot* network_robot = nullptr;
  // Requests from the network (`mba request`), polled every decision
  // cycle; Obey checks and answers them.
  RequestBridge* requests = nullptr;
  // The process's DDS participant, made when a part first needs one: a
  // planner in a process of its own (`planner: {engine: remote}`, served by
  // `mba planner serve`), a robot on the network. Once made, the run also
  // publishes its DTW events (mba/task_events) and each cycle's decision
  // (mba/decision). Null: the run has no network.
  net::ParticipantOnDemand* participant = nullptr;
  net::TopicNames topic_names;  // where the run's topics are, remapped
  bool use_sim_time = true;
  // Ends the run early (SIGINT or SIGTERM in `mba run`): its planner call
  // is stopped, and the records so far are written; summary.json says
  // "stopped": true.
  std::stop_token stop;
  // A program's own parts, registered beside the standard ones before the
  // run makes what the scenario's `architecture:` (and `planner: {engine}`)
  // names (docs/EXTENDING.md).
  std::function<void(RunRegistries&)> add_parts;
};

struct RunResult {
  nlohmann::json summary;  // as written to summary.json
};

// The composition root of a simulated run: the simulator, the workspace, the
// motivations and behaviors the scenario's architecture names (the paper's
// seven and six by default), SNOW and subsumption, ticked in simulated time;
// writes the trace, the event log, the summary and the pictures (map.svg,
// timeline.svg).
[[nodiscard]] RunResult run_scenario(const ScenarioSpec& spec, const RunOptions& options);

}  // namespace mba
