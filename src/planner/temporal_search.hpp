#pragma once

#include <algorithm>
#include <chrono>
#include <optional>
#include <span>
#include <stop_token>
#include <string>
#include <vector>

#include "pddl/ground_task.hpp"
#include "pddl/plan.hpp"
#include "pddl/validator.hpp"
#include "planner/planner.hpp"
#include "planner/search_budget.hpp"
#include "planner/search_options.hpp"
#include "planner/sequential_bound.hpp"
#include "planner/state_evaluator.hpp"
#include "planner/temporal_relaxation.hpp"
#include "planner/timed_states.hpp"

namespace mba::planner {

// Forward search over timed states, as in Sapa and Temporal Fast Downward: a
// state is the facts at a decision epoch with the action ends still pending;
// its successors start an applicable action now, or advance time to the next
// pending end or timed literal (so waiting for a window to open is a step).
// Guided by the temporal relaxation, with helpful actions first and lazy
// evaluation (a state is evaluated when expanded, its children queued with
// its estimate, as in Fast Downward); pruned by admissible bounds against the
// best plan so far, with duplicate states kept at their cheapest.
class TemporalSearch {
 public:
  TemporalSearch(const pddl::GroundTask& task, SearchOptions options);
  SearchOutcome run(std::stop_token stop);

 private:
  using Node = TimedNode;

  // What a best-first phase orders its states by: time, or actions.
  enum class Guidance { Makespan, ActionsWithPending, ActionsToStart };
  // How a phase ended: it searched its whole space (a proof), it ran out
  // of states it may search (which proves nothing: hill climbing, the
  // searches by actions), or it stopped (a plan, its share, the clock).
  enum class PhaseEnd { Exhausted, RanDry, Stopped };
  PhaseEnd run_phase(double weight, bool last_phase, Guidance guidance, std::stop_token stop, SearchOutcome& out);
  PhaseEnd run_hill_climb(std::stop_token stop, SearchOutcome& out);  // hill_climb.cpp
  // The initial state, for a phase to search from; none when it is a goal
  // already, and then the empty plan is recorded (when it is an improvement).
  std::optional<Node> root_to_search(std::vector<Node>& nodes, SearchOutcome& out) const;
  void race_to_a_first_plan(std::stop_token stop, SearchOutcome& out);
  static Guidance guidance_of(const SearchPhase& phase);
  static double heuristic(const Node& node, Guidance guidance);
  // Expands the node stored at `index`: successors with parent, cost and
  // how they were made, and the statistics counted.
  void expand_from(const Node& node, int index, std::vector<Node>& successors, SearchOutcome& out) const;
  void record_plan(std::vector<Node>& nodes, const Node& goal, SearchOutcome& out) const;
  void publish(pddl::Plan plan, double objective, SearchOutcome& out) const;  // the new best plan
  // Polishing (plan_polish.cpp): the best plan's actions other than moves,
  // reordered a few at a time, each order timed by going straight to each
  // action's place and starting it as early as it can; kept when better.
  void polish(std::stop_token stop, SearchOutcome& out);
  std::optional<Node> run_in_order(Node at, std::span<const int> order, double bound, std::vector<Node>* trail,
                                   pddl::Plan* plan, SearchOutcome& out) const;
  std::optional<Node> start_when_possible(Node at, int action, pddl::Plan* plan, SearchOutcome& out) const;
  // Compression (plan_compression.cpp): each step of the best plan moved as
  // early as the plan stays valid; kept when the objective improves.
  void compress(std::stop_token stop, SearchOutcome& out);
  [[nodiscard]] double objective_of(const pddl::ValidationResult& check) const;
  struct BeamCost {
    std::size_t width = 0;
    double seconds = 0.0;
    std::size_t expanded = 0;
  };
  std::size_t width_that_fits(std::size_t wanted, const BeamCost& last, const SearchOutcome& out) const;
  bool run_beam(std::size_t width, std::stop_token stop, SearchOutcome& out);  // true: nothing was left out
  bool settles_where_seen(const Node& node, const SeenCosts& seen) const;

  const pddl::GroundTask& task_;
  SearchOptions options_;
  SequentialBound sequential_;
  TimedStates space_;
  StateEvaluator evaluator_;
  std::chrono::steady_clock::time_point began_;
  SearchBudget budget_;
  std::size_t compressed_plans_ = 0;  // plans_found when the best plan was last compressed
  bool climb_stuck_ = false;          // hill climbing ran dry (a plateau it could not leave): it would again
};

}  // namespace mba::planner
