#pragma once

#include <chrono>
#include <optional>
#include <span>
#include <stop_token>
#include <vector>

#include "pddl/ground_task.hpp"
#include "pddl/plan.hpp"
#include "pddl/validator.hpp"
#include "planner/search_budget.hpp"
#include "planner/search_options.hpp"
#include "planner/sequential_bound.hpp"
#include "planner/state_evaluator.hpp"
#include "planner/timed_states.hpp"

namespace mba::planner {

// How a phase ended: it searched its whole space (a proof), it ran out of
// states it may search (which proves nothing: hill climbing, the searches
// by actions), or it stopped (a plan, its share, the clock).
enum class PhaseEnd { Exhausted, RanDry, Stopped };

// What a best-first phase orders its states by: time, or actions.
enum class Guidance { Makespan, ActionsWithPending, ActionsToStart };

// What a beam of the schedule cost: the next beam runs at the widest that
// should still fit in what is left, by its rate.
struct BeamCost {
  std::size_t width = 0;
  double seconds = 0.0;
  std::size_t expanded = 0;
};

// What the phases of one temporal search share, as Fast Downward's search
// engines share a task, its state registry and its evaluators: the timed
// state space, the relaxation's evaluator, the admissible bounds, the
// budget of time and expansions, and the best plan so far with what
// improves it between phases (compression and polishing).
class SearchContext {
 public:
  using Node = TimedNode;
  using Clock = std::chrono::steady_clock;

  SearchContext(const pddl::GroundTask& task, SearchOptions options);

  [[nodiscard]] const pddl::GroundTask& task() const { return task_; }
  [[nodiscard]] const SearchOptions& options() const { return options_; }
  [[nodiscard]] const TimedStates& space() const { return space_; }
  [[nodiscard]] StateEvaluator& evaluator() { return evaluator_; }
  [[nodiscard]] SearchBudget& budget() { return budget_; }
  [[nodiscard]] BeamCost& last_beam() { return last_beam_; }  // none yet: width 0
  // Where the plans' statistics count their seconds from.
  void start_clock() { began_ = Clock::now(); }
  [[nodiscard]] double seconds_since_start() const;

  // A state's estimate as a phase guided by `guidance` reads it.
  static double heuristic(const Node& node, Guidance guidance);
  // The initial state, for a phase to search from; none when it is a goal
  // already, and then the empty plan is recorded (when it is an improvement).
  std::optional<Node> root_to_search(std::vector<Node>& nodes, SearchOutcome& out) const;
  // Expands the node stored at `index`: successors with parent, cost and
  // how they were made, and the statistics counted.
  void expand_from(const Node& node, int index, std::vector<Node>& successors, SearchOutcome& out) const;
  // The plan to `goal`, through `nodes`, as the new best.
  void record_plan(std::vector<Node>& nodes, const Node& goal, SearchOutcome& out) const;
  void publish(pddl::Plan plan, double objective, SearchOutcome& out) const;  // the new best plan

  // Compression (plan_compression.cpp): each step of the best plan moved as
  // early as the plan stays valid; kept when the objective improves.
  void compress(std::stop_token stop, SearchOutcome& out);
  // Polishing (plan_polish.cpp): the best plan's actions other than moves,
  // reordered a few at a time, each order timed by going straight to each
  // action's place and starting it as early as it can; kept when better.
  void polish(std::stop_token stop, SearchOutcome& out);
  // Detours (plan_detours.cpp): each run of moves between two other actions
  // of the best plan replaced by one move from where it starts to where it
  // ends, when the plan stays valid and no dearer.
  void skip_detours(std::stop_token stop, SearchOutcome& out);

 private:
  std::optional<Node> run_in_order(Node at, std::span<const int> order, double bound, std::vector<Node>* trail,
                                   pddl::Plan* plan, SearchOutcome& out) const;
  std::optional<Node> start_when_possible(Node at, int action, pddl::Plan* plan, SearchOutcome& out) const;
  [[nodiscard]] double objective_of(const pddl::ValidationResult& check) const;
  [[nodiscard]] int move_origin(int action) const;
  [[nodiscard]] std::vector<int> moves_between(int from, int to) const;
  // `trial` valid, its steps given the domain's durations, and no dearer
  // than `best`: its check.
  std::optional<pddl::ValidationResult> valid_no_dearer(pddl::Plan& trial, double best) const;

  const pddl::GroundTask& task_;
  SearchOptions options_;
  SequentialBound sequential_;
  TimedStates space_;
  StateEvaluator evaluator_;
  Clock::time_point began_ = Clock::now();
  SearchBudget budget_;
  std::size_t compressed_plans_ = 0;  // plans_found when the best plan was last compressed
  BeamCost last_beam_;
};

}  // namespace mba::planner
