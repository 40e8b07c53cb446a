#pragma once

#include <algorithm>
#include <chrono>
#include <functional>
#include <optional>
#include <span>
#include <stop_token>
#include <string>
#include <unordered_map>
#include <vector>

#include "pddl/ground_task.hpp"
#include "pddl/interference.hpp"
#include "pddl/plan.hpp"
#include "pddl/validator.hpp"
#include "planner/deadline_check.hpp"
#include "planner/deferred_release.hpp"
#include "planner/location_graph.hpp"
#include "planner/move_relevance.hpp"
#include "planner/planner.hpp"
#include "planner/resource_deadlines.hpp"
#include "planner/sequential_bound.hpp"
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
  struct Pending {
    double end = 0.0;
    int action = -1;
    double duration = 0.0;  // for effects that read ?duration
  };
  // A happening (2a start, 2a+1 end, -(k+1) timed literal k) and its time.
  struct Happened {
    int happening = 0;
    double time = 0.0;
  };
  struct Node {
    pddl::State state;
    std::vector<Pending> pending;  // by end time
    // The happenings within the tolerance before `time`: not only those at
    // `time` (an end at 170.710, then another end at 170.714, leave the
    // first still too close for a start at 170.714 that it interferes with).
    std::vector<Happened> last;
    double time = 0.0;
    double makespan = 0.0;
    std::uint32_t next_til = 0;
    int parent = -1;
    int action = -1;  // the action this node started, if any
    double start = 0.0;
    double duration = 0.0;
    double cost = 0.0;   // objective so far, for duplicates
    double bound = 0.0;  // admissible lower bound on the objective of any plan through it
    double h = 0.0;
    bool preferred = false;  // made by a helpful action of its parent
    bool closed = false;     // popped once already (it may sit in both queues)
    bool waited = false;     // made by waiting for a timed literal with nothing pending
    int steps = 0;           // actions started on the way here
    int h_actions = 0;       // the relaxed plan's actions, by evaluate()
  };

  // The cheapest cost each state was reached at, by key. States made by
  // waiting have a table of their own, keyed with the clock: the state they
  // wait in would dominate them otherwise.
  struct SeenCosts {
    std::unordered_map<std::string, double> states;
    std::unordered_map<std::string, double> waits;
    std::unordered_map<std::string, double>& of(bool waited) { return waited ? waits : states; }
    const std::unordered_map<std::string, double>& of(bool waited) const { return waited ? waits : states; }
    // Whether the state was reached for less than `cost` already.
    [[nodiscard]] bool beaten(bool waited, const std::string& key, double cost) const {
      const auto it = of(waited).find(key);
      return it != of(waited).end() && it->second < cost - 1e-9;
    }
    // Whether `cost` is less than any seen for the state.
    [[nodiscard]] bool improved_by(bool waited, const std::string& key, double cost) const {
      const auto it = of(waited).find(key);
      return it == of(waited).end() || it->second > cost + 1e-9;
    }
    void keep_cheapest(bool waited, const std::string& key, double cost) {
      const auto [it, inserted] = of(waited).try_emplace(key, cost);
      if (!inserted) it->second = std::min(it->second, cost);
    }
  };

  // What a best-first phase orders its states by: time, or actions.
  enum class Guidance { Makespan, ActionsWithPending, ActionsToStart };
  // How a phase ended: it searched its whole space (a proof), it ran out
  // of states it may search (which proves nothing: hill climbing, the
  // searches by actions), or it stopped (a plan, its share, the clock).
  enum class PhaseEnd { Exhausted, RanDry, Stopped };
  PhaseEnd run_phase(double weight, bool last_phase, Guidance guidance, std::stop_token stop, SearchOutcome& out);
  PhaseEnd run_hill_climb(std::stop_token stop, SearchOutcome& out);  // hill_climb.cpp
  // After evaluating a node's parent: the node waits, or starts an action
  // of the parent's relaxed plan (a helpful action, FF's).
  [[nodiscard]] bool is_helpful(const Node& node) const {
    return node.action < 0 || relaxation_.in_relaxed_plan(node.action);
  }
  Node initial_node() const;  // the initial state, at time 0
  // The initial state, for a phase to search from; none when it is a goal
  // already, and then the empty plan is recorded (when it is an improvement).
  std::optional<Node> root_to_search(std::vector<Node>& nodes, SearchOutcome& out) const;
  void race_to_a_first_plan(std::stop_token stop, SearchOutcome& out);
  static Guidance guidance_of(const SearchPhase& phase);
  static double heuristic(const Node& node, Guidance guidance);
  void index_by_trigger();
  void expand(const Node& node, std::vector<Node>& successors) const;
  // Expands the node stored at `index`: successors with parent, cost and
  // how they were made, and the statistics counted.
  void expand_from(const Node& node, int index, std::vector<Node>& successors, SearchOutcome& out) const;
  void start_successors(const Node& node, std::vector<Node>& successors) const;
  // The node that starts action `a` now, if it can (before `next_event`).
  std::optional<Node> start(const Node& node, std::size_t a, double next_event) const;
  double next_event(const Node& node) const;  // the next pending end or timed literal
  std::optional<Node> advance(const Node& node) const;
  // A node that has just started an action, advanced until nothing is pending.
  std::optional<Node> settle(Node started) const;
  // What `last` becomes after `happening` at `time`.
  std::vector<Happened> recent(const Node& node, double time, int happening) const;
  bool conflicts_with_last(const Node& node, double time, int happening) const;
  bool conflicts_with_pending(const Node& node, double time, int happening) const;
  bool invariants_hold(const Node& node) const;
  bool is_goal(const Node& node) const;
  const pddl::Footprint& footprint(int happening) const;
  // With `timeless`, the pending ends count by action and order only, not
  // by when they come (see run_phase).
  std::string key(const Node& node, bool with_clock, bool timeless = false) const;
  double objective(const Node& node, double total_time) const;
  pddl::Plan extract(const std::vector<Node>& nodes, int index) const;
  void record_plan(std::vector<Node>& nodes, const Node& goal, SearchOutcome& out) const;
  void publish(pddl::Plan plan, double objective, SearchOutcome& out) const;  // the new best plan
  pddl::PlanStep step_of(const Node& started) const;                          // the step that made the node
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
  double cheap_bound(const Node& node) const;  // the one-at-a-time bound: no relaxed planning graph
  bool settles_where_seen(const Node& node, const SeenCosts& seen) const;
  bool must_stop(std::stop_token stop, SearchOutcome& out) const;  // cancelled or past the deadline
  // A phase's share: `fraction` of the time and expansions left, from now.
  void share_what_is_left(double fraction, const SearchOutcome& out);
  bool past_phase_share(const SearchOutcome& out) const;
  bool out_of_budget(SearchOutcome& out) const;  // the expansion budget is spent
  std::vector<ScheduledEnd> scheduled_ends(const Node& node) const;
  bool evaluate(Node& node);
  // Dead end (infinity) when the windowed actions in `required` cannot all
  // be done in time; else a lower bound on the time they still take.
  double window_work_ahead(const Node& node, std::span<const ScheduledEnd> pending,
                           std::span<const int> required) const;

  const pddl::GroundTask& task_;
  SearchOptions options_;
  TemporalRelaxation relaxation_;
  SequentialBound sequential_;
  std::vector<pddl::Footprint> start_footprints_;
  std::vector<pddl::Footprint> end_footprints_;
  std::vector<pddl::Footprint> til_footprints_;
  std::vector<int> key_atoms_;               // atoms that can be true and false: the others tell no states apart
  std::vector<int> key_atoms_at_rest_;       // the same without those only timed literals change
  std::vector<int> untriggered_;             // actions that need no fact at start
  std::vector<int> trigger_atoms_;           // the facts actions are filed under
  std::vector<std::vector<int>> triggered_;  // per trigger fact, its actions
  std::vector<char> fluent_in_key_;          // fluents some condition reads; accumulators such as (travelled) are not
  bool everything_one_at_a_time_ = false;    // every action is in the agent's one-at-a-time group
  std::optional<MoveRelevance> move_relevance_;  // when detours can never pay: moves only to places still needed
  std::optional<ResourceDeadlines> resource_deadlines_;  // when goals wait for resources in windows
  std::vector<char> usable_;                             // scratch for evaluate: the actions the relaxation may use
  bool metric_monotone_ = true;                          // the bound may prune by the metric
  std::chrono::steady_clock::time_point began_;
  std::chrono::steady_clock::time_point phase_deadline_ = std::chrono::steady_clock::time_point::max();
  std::size_t phase_expansions_ = 0;  // 0: no share of expansions
  std::size_t compressed_plans_ = 0;  // plans_found when the best plan was last compressed
  bool climb_stuck_ = false;          // hill climbing ran dry (a plateau it could not leave): it would again
};

}  // namespace mba::planner
