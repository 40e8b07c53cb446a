#pragma once

#include <optional>
#include <span>
#include <vector>

#include "pddl/ground_task.hpp"
#include "planner/resource_deadlines.hpp"
#include "planner/sequential_bound.hpp"
#include "planner/temporal_relaxation.hpp"
#include "planner/timed_states.hpp"

namespace mba::planner {

// What the phases of the temporal search know of a state before they
// expand it: whether it is a dead end, an admissible lower bound on the
// objective of any plan through it, and the estimates that guide them. The
// temporal relaxation (a relaxed planning graph over time), the agent's
// one-at-a-time work, its windows one after another, and resources waited
// for in windows each bound it; the largest holds.
class StateEvaluator {
 public:
  StateEvaluator(const pddl::GroundTask& task, const SequentialBound& sequential, const TimedStates& space);

  // Sets the node's h (time still to the goals), h_actions (the relaxed
  // plan's actions), bound and cost; false for a dead end.
  bool evaluate(TimedNode& node);
  // After evaluating a node's parent: the node waits, or starts an action
  // of the parent's relaxed plan (a helpful action, FF's).
  [[nodiscard]] bool is_helpful(const TimedNode& node) const {
    return node.action < 0 || relaxation_.in_relaxed_plan(node.action);
  }
  // The one-at-a-time bound alone, with no relaxed planning graph: cheap
  // enough to rank every candidate of a beam.
  [[nodiscard]] double cheap_bound(const TimedNode& node) const;

 private:
  // Dead end (infinity) when the windowed actions in `required` cannot all
  // be done in time; else a lower bound on the time they still take.
  [[nodiscard]] double window_work_ahead(const TimedNode& node, std::span<const ScheduledEnd> pending,
                                         std::span<const int> required) const;

  const pddl::GroundTask& task_;
  const SequentialBound& sequential_;
  const TimedStates& space_;
  TemporalRelaxation relaxation_;
  std::optional<ResourceDeadlines> resource_deadlines_;  // when goals wait for resources in windows
  std::vector<char> usable_;                             // scratch: the actions the relaxation may use
};

}  // namespace mba::planner
