#pragma once

#include <string>
#include <vector>

#include "evaluation/eval_runner.hpp"

namespace mba::evaluation {

// What an evaluation asks of the robot with the planner (issue 13).
inline constexpr double kGuardShareTarget = 0.95;    // of the oracle's bound
inline constexpr double kLongestStandstillS = 60.0;  // no longer stand with work to do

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
};

struct Totals {
  int scenarios = 0;
  int oracle_guards = 0;
  RunTotals on;
  RunTotals off;
};

[[nodiscard]] Totals totals_of(const std::vector<CaseResult>& results);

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
