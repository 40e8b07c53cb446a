#pragma once

// The temporal search's schedule of phases, its options and what it comes back with.

#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "pddl/plan.hpp"
#include "planner/deferred_release.hpp"
#include "planner/planner.hpp"
#include "planner/temporal_relaxation.hpp"

namespace mba::planner {

struct SearchPhase {
  enum Kind {
    Beam,       // breadth-first, the `parameter` best states per depth: incomplete, bounded work
    FirstPlan,  // greedy weighted A* (weight `parameter`) until a first plan; skipped once there is one
    // Weighted A* over the number of actions (weight `parameter` on FF's
    // count of the relaxed plan's actions), as LAMA and POPF look for any
    // plan at all, until a plan better than the best so far: time plays no
    // part, which is what gets it through domains where the search by time
    // drowns (many objects, many equally timed orders). Greedy counts the
    // ends still pending as actions to do, and so lets each action end
    // before the next: fewest actions. Concurrent counts only actions still
    // to start, and so starts every helpful action it can at once: plans
    // whose agents work side by side.
    Greedy,
    Concurrent,
    Complete,  // weighted A* (weight `parameter`) until the space is exhausted: proves optimality
    // Enforced hill climbing by the count of the relaxed plan's actions, over
    // helpful actions only (FF, POPF), until a first plan; skipped once there
    // is one, or once it has met a plateau it cannot leave. No parameter.
    HillClimb,
  };
  Kind kind = Complete;
  double parameter = 1.0;
};

// The default schedules. Where one agent does every action, one at a time
// (the robot domain), the order of its tasks decides the makespan: small
// beams give a good first plan in milliseconds, greedy best-first search by
// time follows if they find none, wider beams (each bounded by the best plan
// so far) improve it, and a complete A* last proves the best plan optimal or
// runs out of time. Anywhere else (many agents, actions that overlap) a
// beam by time can search long without reaching a goal: greedy search by
// actions finds a first plan, and the same beams and A* improve it.
std::vector<SearchPhase> one_agent_phases();
std::vector<SearchPhase> general_phases();

struct SearchOptions {
  // Dependent happenings are this far apart, more than the validator's (and
  // VAL's) tolerance of 0.01 s, so that VAL accepts every plan.
  double epsilon = 0.02;
  double tolerance = 0.01;
  bool anytime = true;
  // The phases, in order, as Fast Downward's iterated search; empty: the
  // default for the task's shape (default_phases). Without `anytime` the
  // first plan ends the search.
  std::vector<SearchPhase> phases;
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
