#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "pddl/ground_task.hpp"
#include "pddl/interference.hpp"
#include "pddl/plan.hpp"
#include "planner/move_relevance.hpp"
#include "planner/sequential_bound.hpp"
#include "planner/temporal_relaxation.hpp"

namespace mba::planner {

// An action started and not yet ended.
struct PendingEnd {
  double end = 0.0;
  int action = -1;
  double duration = 0.0;  // for effects that read ?duration
};

// A happening (2a start, 2a+1 end, -(k+1) timed literal k) and its time.
struct Happened {
  int happening = 0;
  double time = 0.0;
};

// A state of the timed search: the facts at a decision epoch with the
// action ends still pending, and what the searches note on it.
struct TimedNode {
  pddl::State state;
  std::vector<PendingEnd> pending;  // by end time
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
  int h_actions = 0;       // the relaxed plan's actions, by the evaluation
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

// The space every phase of the temporal search walks, as in Sapa and
// Temporal Fast Downward: a node's successors start an applicable action
// now, or advance time to the next pending end or timed literal (so that
// waiting for a window to open is a step). Dependent happenings are
// `epsilon` apart and interfere within `tolerance`, as the validator says.
// Where one agent does every action one at a time, a started action is
// settled to its end at once; where detours can never pay (MoveRelevance),
// moves go only to places still needed.
class TimedStates {
 public:
  TimedStates(const pddl::GroundTask& task, const SequentialBound& sequential, double epsilon, double tolerance);

  [[nodiscard]] const pddl::GroundTask& task() const { return task_; }
  // Every action is in the agent's one-at-a-time group.
  [[nodiscard]] bool one_agent() const { return everything_one_at_a_time_; }
  // The metric only grows as time passes and accumulators grow, so a lower
  // bound on time bounds it too.
  [[nodiscard]] bool metric_monotone() const { return metric_monotone_; }
  [[nodiscard]] const std::optional<MoveRelevance>& move_relevance() const { return move_relevance_; }

  [[nodiscard]] TimedNode initial_node() const;  // the initial state, at time 0
  void expand(const TimedNode& node, std::vector<TimedNode>& successors) const;
  // Only the successors that start an action now, not settled.
  void start_successors(const TimedNode& node, std::vector<TimedNode>& successors) const;
  // The node that starts action `a` now, if it can (before `next_event`).
  [[nodiscard]] std::optional<TimedNode> start(const TimedNode& node, std::size_t a, double next_event) const;
  [[nodiscard]] double next_event(const TimedNode& node) const;  // the next pending end or timed literal
  [[nodiscard]] std::optional<TimedNode> advance(const TimedNode& node) const;
  // A node that has just started an action, advanced until nothing is pending.
  [[nodiscard]] std::optional<TimedNode> settle(TimedNode started) const;
  [[nodiscard]] bool is_goal(const TimedNode& node) const;
  // A state's identity for duplicate detection. With `timeless`, the
  // pending ends count by action and order only, not by when they come.
  [[nodiscard]] std::string key(const TimedNode& node, bool with_clock, bool timeless = false) const;
  [[nodiscard]] double objective(const TimedNode& node, double total_time) const;
  [[nodiscard]] std::vector<ScheduledEnd> scheduled_ends(const TimedNode& node) const;
  [[nodiscard]] pddl::PlanStep step_of(const TimedNode& started) const;  // the step that made the node
  // The plan that reaches nodes[index], by its parents.
  [[nodiscard]] pddl::Plan extract(const std::vector<TimedNode>& nodes, int index) const;

 private:
  void index_by_trigger();
  // What `last` becomes after `happening` at `time`.
  [[nodiscard]] std::vector<Happened> recent(const TimedNode& node, double time, int happening) const;
  [[nodiscard]] bool conflicts_with_last(const TimedNode& node, double time, int happening) const;
  [[nodiscard]] bool conflicts_with_pending(const TimedNode& node, double time, int happening) const;
  [[nodiscard]] bool invariants_hold(const TimedNode& node) const;
  [[nodiscard]] const pddl::Footprint& footprint(int happening) const;

  const pddl::GroundTask& task_;
  const SequentialBound& sequential_;
  double epsilon_;
  double tolerance_;
  std::vector<pddl::Footprint> start_footprints_;
  std::vector<pddl::Footprint> end_footprints_;
  std::vector<pddl::Footprint> til_footprints_;
  std::vector<int> key_atoms_;               // atoms that can be true and false: the others tell no states apart
  std::vector<int> key_atoms_at_rest_;       // the same without those only timed literals change
  std::vector<int> untriggered_;             // actions that need no fact at start
  std::vector<int> trigger_atoms_;           // the facts actions are filed under
  std::vector<std::vector<int>> triggered_;  // per trigger fact, its actions
  std::vector<char> fluent_in_key_;          // fluents some condition reads; accumulators such as (travelled) are not
  bool everything_one_at_a_time_ = false;
  bool metric_monotone_ = true;
  std::optional<MoveRelevance> move_relevance_;
};

}  // namespace mba::planner
