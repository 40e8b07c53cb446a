#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "evaluation/place_distances.hpp"
#include "scenario/scenario_spec.hpp"

namespace mba::evaluation {

// One scenario of an evaluation, with what the oracle says of it: run once
// with the planner on and once with it off.
struct EvalCase {
  std::string name;             // unique in the evaluation: its runs' folder
  std::string map;              // the map's short name (office, lab)
  std::string family = "file";  // what a generated scenario was made to test; "file" for a given one
  ScenarioSpec spec;
  std::optional<std::uint64_t> seed;  // overrides the scenario's
  int guards_total = 0;               // Guards requested and not cancelled by a request
  int deliveries_total = 0;
  int oracle_guards = 0;  // at most this many Guards can be kept on time
  // Whether the oracle's bound speaks for the scenario's timed tasks: it
  // knows only Guards, so a scenario with other tasks of its application
  // (a talk, a desk's hours) competing with them is left out of the share
  // of the bound kept, and judged against planner off alone.
  bool oracle_applies = true;
  std::vector<std::string> oracle_chain;
  double deliveries_lower_bound_s = 0.0;  // no robot has done every delivery sooner
  // Requests a later request cancels: no robot is to be judged on them.
  std::set<std::string> excluded;
};

// The case of a scenario on `map` (the map its waypoints name).
[[nodiscard]] EvalCase make_case(std::string name, ScenarioSpec spec, std::optional<std::uint64_t> seed,
                                 const PlaceDistances& map);

// A map's short name: its waypoints file's name without `.waypoints.yaml`.
[[nodiscard]] std::string map_name(const std::filesystem::path& waypoints_file);

}  // namespace mba::evaluation
