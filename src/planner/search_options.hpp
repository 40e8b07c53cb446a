#pragma once

// The temporal search's schedule of phases, its options and what it comes back with.

#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "pddl/plan.hpp"
#include "planner/deferred_release.hpp"
#include "planner/planner.hpp"
#include "planner/temporal_relaxation.hpp"

namespace mba::planner {

class PhaseRegistry;

// One phase of a schedule as its text names it ("beam:16"): a kind the
// PhaseRegistry knows and its parameter (0 for a kind that takes none).
struct PhaseSpec {
  std::string kind;
  double parameter = 0.0;
};

// The default schedules. Where one agent does every action, one at a time
// (the robot domain), the order of its tasks decides the makespan: small
// beams give a good first plan in milliseconds, greedy best-first search by
// time follows if they find none, wider beams (each bounded by the best plan
// so far) improve it, and a complete A* last proves the best plan optimal or
// runs out of time. Anywhere else (many agents, actions that overlap) a
// beam by time can search long without reaching a goal: greedy search by
// actions finds a first plan, and the same beams and A* improve it.
std::vector<PhaseSpec> one_agent_phases();
std::vector<PhaseSpec> general_phases();

struct SearchOptions {
  // Dependent happenings are this far apart, more than the validator's (and
  // VAL's) tolerance of 0.01 s, so that VAL accepts every plan.
  double epsilon = 0.02;
  double tolerance = 0.01;
  bool anytime = true;
  // The phases, in order, as Fast Downward's iterated search; empty: the
  // default for the task's shape (one_agent_phases, general_phases). Without `anytime` the
  // first plan ends the search.
  std::vector<PhaseSpec> phases;
  // The kinds of phase the schedule may name; none: the standard ones
  // (register_standard_phases). Must outlive the search.
  const PhaseRegistry* registry = nullptr;
  // In anytime runs, after a phase that found a plan: local search over the
  // order of its actions other than moves (where MoveRelevance holds).
  bool polish = true;
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  std::size_t max_expansions = 0;  // 0: none; reaching it ends the search as a deadline does
  std::function<void(const pddl::Plan&, double objective)> on_plan;  // each improvement, as it is found
  // Where each phase's states go when it ends, to be freed away from the
  // search's caller; none: freed in place, before the search returns.
  DeferredRelease* spent_states = nullptr;
};

struct SearchOutcome {
  std::optional<pddl::Plan> best;
  double best_objective = kUnreachable;
  bool exhausted = false;       // the space was searched to the end
  bool proven_optimal = false;  // exhausted, with a bound that is safe for the metric
  bool timed_out = false;
  bool cancelled = false;
  SearchStatistics statistics;
};

}  // namespace mba::planner
