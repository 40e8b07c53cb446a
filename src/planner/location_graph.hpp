#pragma once

#include <optional>
#include <span>
#include <vector>

#include "pddl/ground_task.hpp"
#include "planner/temporal_relaxation.hpp"

namespace mba::planner {

// Where a one-at-a-time agent is. Found in the ground task, not assumed: a
// family of atoms, exactly one true at the start, that only "moves" change,
// each move an action of the agent's one-at-a-time group that takes one
// atom of the family away at its start and gives another at its end, in a
// fixed time (the robot domain's (at r p) and goto). With it, the search
// knows the shortest travel time between any two places, which no
// relaxation that ignores deletions can see: the agent leaves where it was.
class LocationGraph {
 public:
  // `one_at_a_time`: per action, whether it is in the agent's group.
  static std::optional<LocationGraph> find(const pddl::GroundTask& task, std::span<const char> one_at_a_time);

  [[nodiscard]] std::size_t size() const { return atoms_.size(); }
  // The place an atom stands for, or -1 when it is not a place.
  [[nodiscard]] int place_of_atom(int atom) const { return place_of_atom_[static_cast<std::size_t>(atom)]; }
  [[nodiscard]] int atom_of_place(int place) const { return atoms_[static_cast<std::size_t>(place)]; }
  [[nodiscard]] bool is_move(int action) const { return move_to_[static_cast<std::size_t>(action)] >= 0; }
  [[nodiscard]] int move_destination(int action) const { return move_to_[static_cast<std::size_t>(action)]; }
  // Shortest travel time between two places (infinity when unreachable).
  [[nodiscard]] double travel(int from, int to) const {
    return travel_[static_cast<std::size_t>(from) * atoms_.size() + static_cast<std::size_t>(to)];
  }
  // Where the agent is in `state`, or where the move under way takes it
  // (with its end among `pending`); -1 when neither.
  [[nodiscard]] int where(const pddl::State& state, std::span<const ScheduledEnd> pending) const;

 private:
  std::vector<int> atoms_;  // place -> atom
  std::vector<int> place_of_atom_;
  std::vector<int> move_to_;  // action -> destination place, -1 when not a move
  std::vector<double> travel_;
};

}  // namespace mba::planner
