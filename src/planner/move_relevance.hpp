#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "pddl/ground_task.hpp"
#include "planner/location_graph.hpp"

namespace mba::planner {

// Which moves are worth making from a state: only to a place where some
// action that can still happen needs the agent, or that the goal names. A
// robot with twenty places and three tasks left has three moves to try,
// not twenty.
//
// It prunes no best plan where a detour can never pay: when the agent does
// one thing at a time, every move goes straight to any place in the
// shortest time there is, a move needs nothing but where it leaves from and
// the agent being free and changes nothing but the place and accumulators
// that grow with its duration, and every other action needs the agent at a
// place. Then the moves between two other actions can always be replaced by
// one straight move to the second one's place, no later and no dearer. Where
// the task does not show all this, `find` gives nothing and no move is
// pruned.
class MoveRelevance {
 public:
  // `read_fluents`: per fluent, whether a condition, a duration or an effect
  // reads it (the others only accumulate).
  static std::optional<MoveRelevance> find(const pddl::GroundTask& task, const LocationGraph& places, int group_atom,
                                           std::span<const char> read_fluents);

  // Per place, whether it is worth going to from `state`, before timed
  // literal `next_til`, with the ends of `pending` still to come.
  void needed_places(const pddl::State& state, std::uint32_t next_til, std::span<const ScheduledEnd> pending,
                     std::vector<char>& needed) const;
  // Per action, whether some best plan from `state` may use it: every action
  // but the moves to places not needed.
  void usable_actions(const pddl::State& state, std::uint32_t next_til, std::span<const ScheduledEnd> pending,
                      std::vector<char>& usable) const;

  // The place an action needs the agent at when it starts (every action has one).
  [[nodiscard]] int start_place(int action) const { return start_place_[static_cast<std::size_t>(action)]; }
  // The fastest move from one place to another; -1 when there is none.
  [[nodiscard]] int straight_move(int from, int to) const {
    return straight_move_[static_cast<std::size_t>(from) * place_atoms_.size() + static_cast<std::size_t>(to)];
  }

 private:
  // An action other than a move, as the liveness test reads it.
  struct Other {
    std::vector<int> needs;        // atoms its start needs true
    std::vector<int> needs_false;  // atoms its start needs false
    std::vector<int> gives;        // atoms it adds, at start or end
    std::vector<int> places;       // the places its conditions name
  };

  explicit MoveRelevance(const pddl::GroundTask& task) : task_(task) {}

  const pddl::GroundTask& task_;
  std::vector<int> place_atoms_;              // place -> atom
  std::vector<std::vector<int>> moves_into_;  // place -> the moves that go there
  std::vector<int> start_place_;              // action -> place
  std::vector<int> straight_move_;            // from * places + to -> action
  std::vector<Other> others_;
  std::vector<char> can_become_false_;  // some action or timed literal deletes it
  std::vector<int> goal_places_;
  // Scratch for needed_places, reused: the search asks for every state.
  mutable std::vector<char> achievable_;
  mutable std::vector<char> alive_;
  mutable std::vector<char> needed_;
};

}  // namespace mba::planner
