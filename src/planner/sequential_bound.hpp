#pragma once

#include <span>
#include <vector>

#include "pddl/ground_task.hpp"
#include "planner/location_graph.hpp"
#include "planner/temporal_relaxation.hpp"

namespace mba::planner {

// An admissible bound for agents that do one thing at a time. When every
// action that touches some fact u needs it at start, deletes it at start
// and gives it back at end (the robot domain's `idle`), those actions never
// overlap. Facts that every plan must still achieve, each only by such
// actions (action landmarks: (delivered m1) by its give-message, (at r p3)
// by some goto to p3), then need at least the sum of their cheapest
// achievers' durations, one after the other. The relaxed planning graph's
// bound takes the longest chain; this takes the sum, which is what makes
// pruning bite when one robot has many tasks.
class SequentialBound {
 public:
  explicit SequentialBound(const pddl::GroundTask& task);

  // Time still needed from `state` at `now`; 0 when the task has no such
  // one-at-a-time group. With `required`, also the one-at-a-time actions
  // every plan from `state` must still run: the only achievers of facts
  // still needed (a Guard's guard action), found in the same pass.
  [[nodiscard]] double estimate(const pddl::State& state, double now, std::span<const ScheduledEnd> pending,
                                std::vector<int>* required = nullptr) const;
  // How long after `now` the group's action under way ends (0: none is).
  [[nodiscard]] double busy_for(double now, std::span<const ScheduledEnd> pending) const;
  // Where the agent is, when the task says so (see LocationGraph).
  [[nodiscard]] const std::optional<LocationGraph>& locations() const { return locations_; }
  // Per action, whether it is in the one-at-a-time group (empty: no group).
  [[nodiscard]] std::span<const char> one_at_a_time() const { return in_group_; }
  // The fact the group's actions hold while they run (the robot's `idle`); -1: no group.
  [[nodiscard]] int group_atom() const { return group_atom_; }

 private:
  struct Landmark {
    int atom = -1;
    bool goal = false;
    bool counted = false;  // its achievers are disjoint from those of every counted landmark before it
    double cheapest = 0.0;
    int sole_achiever = -1;    // the one action that achieves it, if only one does
    std::vector<int> parents;  // landmarks whose achievers all need this one
  };

  template <typename Visit>
  void for_each_needed(const pddl::State& state, std::span<const ScheduledEnd> pending, Visit&& visit) const;
  bool needed(std::size_t landmark, const pddl::State& state, std::span<const char> arriving,
              std::vector<signed char>& memo) const;

  const pddl::GroundTask& task_;
  int group_atom_ = -1;
  std::vector<char> in_group_;
  std::vector<Landmark> landmarks_;
  std::optional<LocationGraph> locations_;
  // Scratch for estimates, reused: the search calls them for every state.
  mutable std::vector<char> arriving_;
  mutable std::vector<signed char> memo_;
};

}  // namespace mba::planner
