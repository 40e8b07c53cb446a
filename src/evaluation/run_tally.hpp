#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

namespace mba::evaluation {

// What one run achieved, from its summary.json (docs/SCENARIOS.md).
struct RunTally {
  int guards_total = 0;
  int guards_kept = 0;  // Guards with on_time true
  int deliveries_total = 0;
  int deliveries_done = 0;  // Deliver-Message completed
  int cancelled = 0;        // tasks the robot gave up (cancelled, not by a request)
  int pending = 0;          // tasks still open at the end
  int failed = 0;
  double longest_standstill_s = 0.0;
  std::optional<double> longest_standstill_at_s;
  int collisions = 0;
  int planner_calls = 0;
  double distance_m = 0.0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
};

// Tasks whose request is in `excluded` (cancelled by a later request) are
// not counted.
[[nodiscard]] RunTally tally_run(const nlohmann::json& summary, const std::set<std::string>& excluded = {});

[[nodiscard]] nlohmann::json to_json(const RunTally& tally);

}  // namespace mba::evaluation
