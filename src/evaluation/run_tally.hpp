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
  double planner_cpu_s = 0.0;           // in all
  double planner_longest_call_s = 0.0;  // CPU time of its longest call
  // Every high-level task, and those with a hard deadline: a period (on
  // time, as the summary says) or a desk's hours (Register: done at all
  // means done within them).
  int tasks_total = 0;
  int tasks_done = 0;
  int deadlines_total = 0;
  int deadlines_kept = 0;
  // When the last task was done (0 when none was): how long the work took.
  double last_done_s = 0.0;
  double lowest_battery = 1.0;
  int recharges = 0;  // Survive's interventions
  int preempted = 0;  // of them, those that took the robot away from a plan under way
  double distance_m = 0.0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
};

// Tasks whose request is in `excluded` (cancelled by a later request) are
// not counted.
[[nodiscard]] RunTally tally_run(const nlohmann::json& summary, const std::set<std::string>& excluded = {});

[[nodiscard]] nlohmann::json to_json(const RunTally& tally);

}  // namespace mba::evaluation
