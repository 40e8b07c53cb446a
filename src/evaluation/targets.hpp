#pragma once

#include <map>
#include <string>
#include <vector>

#include "evaluation/eval_runner.hpp"

namespace mba::evaluation {

// What an evaluation asks of the robot with the planner (issues 13 and 30).
inline constexpr double kGuardShareTarget = 0.97;    // of the oracle's bound
inline constexpr double kLongestStandstillS = 60.0;  // no longer stand with work to do
// With as many Guards kept as planner off, the last task done no later than
// this share of planner off's time.
inline constexpr double kLaterShare = 1.10;
// The battery never below what Survive keeps for arriving at the dock
// (dock_reserve): a robot that starts far from the dock with little left
// may go below Survive's floor on its way there, never to empty.
inline constexpr double kLowestBattery = 0.05;

// The runs of one kind (planner on, or off) added up.
struct RunTotals {
  int guards_kept = 0;
  int guards_total = 0;
  int deliveries_done = 0;
  int deliveries_total = 0;
  int cancelled = 0;
  int pending = 0;
  int failed = 0;
  int collisions = 0;
  double longest_standstill_s = 0.0;
  std::string longest_standstill_in;  // the scenario it happened in
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double distance_m = 0.0;
  double last_done_s = 0.0;  // summed over the scenarios
  int tasks_done = 0;
  int tasks_total = 0;
  int deadlines_kept = 0;
  int deadlines_total = 0;
  double lowest_battery = 1.0;
  std::string lowest_battery_in;
  int recharges = 0;
  int preempted = 0;
  int planner_calls = 0;
  double planner_cpu_s = 0.0;
  double planner_longest_call_s = 0.0;
};

struct Totals {
  int scenarios = 0;
  int oracle_guards = 0;                  // over the scenarios the oracle applies to
  int on_guards_bounded = 0;              // the Guards planner on kept in those
  double deliveries_lower_bound_s = 0.0;  // summed
  int worse = 0;                          // scenarios worse with the planner (is_worse)
  RunTotals on;
  RunTotals off;
};

[[nodiscard]] Totals totals_of(const std::vector<CaseResult>& results);
// The totals of each family, by name.
[[nodiscard]] std::map<std::string, Totals> totals_by_family(const std::vector<CaseResult>& results);

// Worse with the planner than without on the same scenario and seed: fewer
// hard deadlines kept (Guards; talks and desks in the Challenge), fewer
// deliveries (or tasks) done, or, with as many kept and no more done, the
// last task done more than 10 % later.
[[nodiscard]] bool is_worse(const CaseResult& r);
[[nodiscard]] bool is_later(const CaseResult& r);

// One target and whether the evaluation met it.
struct Target {
  std::string name;
  bool met = false;
  std::string detail;  // the numbers
};

// One scenario (or "all", for a target over the totals) that misses a target.
struct Violation {
  std::string scenario;
  std::string what;
  std::string numbers;
};

struct Verdict {
  std::vector<Target> targets;
  std::vector<Violation> violations;
  [[nodiscard]] bool met() const { return violations.empty(); }
};

// The targets, with the planner: Guards kept at least 95 % of the oracle's
// bound over all scenarios; every delivery done; in no scenario fewer Guards
// kept or deliveries done than with the planner off; no stand-still longer
// than 60 s; no collision.
[[nodiscard]] Verdict check_targets(const std::vector<CaseResult>& results);

}  // namespace mba::evaluation
