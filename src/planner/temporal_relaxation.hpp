#pragma once

#include <array>
#include <limits>
#include <span>
#include <vector>

#include "pddl/ground_task.hpp"
#include "planner/deadline_check.hpp"

namespace mba::planner {

inline constexpr double kUnreachable = std::numeric_limits<double>::infinity();

// An action end already scheduled when the relaxation is evaluated.
struct ScheduledEnd {
  double time = 0.0;
  int action = -1;
};

struct RelaxedEstimate {
  double earliest_goal = kUnreachable;  // h_max: admissible lower bound on the time still needed
  double relaxed_plan = kUnreachable;   // the durations of a relaxed plan: informative, not admissible
  // The actions that relaxed plan starts (FF's heuristic, which guides a
  // search for any plan, not a quick one): the ends already pending are
  // not among them.
  int relaxed_actions = 0;
  [[nodiscard]] bool dead_end() const { return earliest_goal == kUnreachable; }
};

// The temporal relaxed planning graph of Sapa and POPF: ignoring deletions,
// the earliest time each fact can hold, with action ends at start +
// duration and timed literals at their times. A numeric condition counts as
// a fact of its own: it holds from the start where it holds in the state,
// else from the first effect that may move it its way (a plane's fuel by a
// refuel, not by a flight); how much any effect changes is not followed. Its goal time
// is admissible for makespan; the relaxed plan extracted from it adds up
// durations, which is what guides a one-robot-does-everything domain best.
class TemporalRelaxation {
 public:
  explicit TemporalRelaxation(const pddl::GroundTask& task);

  // With `usable` (per action; empty: all), only those actions: leaving out
  // actions that no best plan from `state` needs (see MoveRelevance) keeps
  // the bound admissible and makes it tighter and cheaper.
  RelaxedEstimate estimate(const pddl::State& state, double now, std::span<const ScheduledEnd> pending,
                           std::size_t next_timed_literal, std::span<const char> usable = {});
  // Whether the relaxed plan of the last estimate uses `action`: starting it
  // is a helpful action (FF), which the search tries first.
  [[nodiscard]] bool in_relaxed_plan(int action) const { return in_plan_[static_cast<std::size_t>(action)] != 0; }
  // After an estimate, relative to its `now`: the earliest start of `action`
  // in the relaxation (infinity when it cannot start), and the latest time
  // by which it must end for the windows it needs throughout (infinity when
  // none closes).
  [[nodiscard]] double relaxed_start(int action) const { return relaxed_start_[static_cast<std::size_t>(action)]; }
  [[nodiscard]] double latest_end(int action) const;
  // After an estimate, relative to its `now`: the earliest start at or after
  // `start` at which every window-only fact the action needs holds long
  // enough; infinity when no window fits.
  [[nodiscard]] double fit_in_windows(std::size_t action, double start, double duration) const;
  // After an estimate, relative to its `now`: when `atom`, a fact that only
  // timed literals change (see pddl::GroundTask::clock_atoms), holds.
  [[nodiscard]] std::span<const OpenInterval> windows(int atom) const {
    return windows_[static_cast<std::size_t>(atom)];
  }

 private:
  struct Precondition {
    int action;
    double offset;  // how long after its start the action needs the fact
  };
  struct Supporter {
    int action = -1;  // -1: true now, a timed literal, or a scheduled end
  };

  void achieve(int atom, double time, int action);
  // The parts of estimate(): what holds from the start (now, the pending
  // ends, the timed literals; returns when the last pending end comes,
  // relative to now), an action or derived rule whose needs are met,
  // the facts settled in the order of their times, and the relaxed plan
  // read back from the goal's supporters.
  double start_graph(const pddl::State& state, double now, std::span<const ScheduledEnd> pending,
                     std::size_t next_timed_literal);
  void fire(std::size_t node, std::span<const char> usable);
  void settle(std::span<const char> usable);
  [[nodiscard]] RelaxedEstimate relaxed_plan(double last_pending);
  void index_numeric_conditions();
  // Each fact of the graph: the atoms, then the numeric conditions.
  [[nodiscard]] int numeric_fact(std::size_t condition) const {
    return static_cast<int>(task_.atom_names.size() + condition);
  }
  // Calls f(fact) for each fact the condition needs: its positive literals
  // and its numeric comparisons (`first_numeric` is the first comparison's
  // index among the numeric conditions).
  template <typename F>
  void for_each_needed_fact(const pddl::GroundCondition& c, std::size_t first_numeric, F&& f) const {
    for (const auto& l : c.literals)
      if (l.positive) f(l.atom);
    for (std::size_t k = 0; k < c.numeric.size(); ++k) f(numeric_fact(first_numeric + k));
  }
  void open_windows(const pddl::State& state, double now, std::size_t next_timed_literal);

  using Window = OpenInterval;

  struct NumericFact {
    const pddl::NumericCondition* condition;
    int node;  // the action (for ?duration) or -1: the goal's
  };

  const pddl::GroundTask& task_;
  std::vector<NumericFact> numeric_;
  // Per action, the index of the first numeric condition of its at-start,
  // over-all and at-end conditions (each a run); then the goal's.
  std::vector<std::array<std::size_t, 3>> first_numeric_;
  std::size_t goal_numeric_ = 0;
  // Per action, the numeric conditions its start and its end may make true.
  std::vector<std::vector<int>> helps_at_start_;
  std::vector<std::vector<int>> helps_at_end_;
  std::vector<std::vector<Precondition>> needed_by_;  // fact -> actions
  std::vector<int> goal_facts_;                       // each once
  bool settled_in_time_order_ = true;                 // see settle()
  std::vector<int> precondition_count_;
  std::vector<double> constant_duration_;  // NaN when it depends on the state
  // Facts only timed literals change (a Guard's window): an action that needs
  // one must fit inside one of its windows, which is what makes a missed
  // deadline a dead end here instead of a surprise deep in the search.
  std::vector<char> window_only_;
  std::vector<std::vector<std::pair<int, bool>>> window_needs_;  // action -> (atom, needed over all)
  std::vector<std::vector<Window>> windows_;                     // atom -> windows, relative to now
  // Scratch, reused between calls.
  std::vector<double> fact_time_;
  std::vector<Supporter> supporter_;
  std::vector<int> unmet_;
  std::vector<double> earliest_start_;
  std::vector<double> relaxed_start_;
  std::vector<double> duration_;
  std::vector<char> in_plan_;
  std::vector<std::pair<double, int>> heap_;
  std::vector<char> goal_left_;  // per fact: a goal fact not yet settled
};

}  // namespace mba::planner
