#include "planner/location_graph.hpp"

#include <algorithm>
#include <numeric>

namespace mba::planner {
namespace {

// Beyond this many places the all-pairs table costs more than it saves.
constexpr std::size_t kMaxPlaces = 400;

int find_root(std::vector<int>& parent, int x) {
  while (parent[static_cast<std::size_t>(x)] != x) {
    parent[static_cast<std::size_t>(x)] = parent[parent[static_cast<std::size_t>(x)]];
    x = parent[static_cast<std::size_t>(x)];
  }
  return x;
}

// The atom an action deletes at start and the one it adds at end, other
// than those it gives back (the group's own fact) and those nothing ever
// adds (a mark that the agent has moved at all, such as the Challenge's
// (fresh ?r)): a candidate move.
std::optional<std::pair<int, int>> move_atoms(const pddl::GroundAction& a, const std::vector<char>& ever_added) {
  if (!a.durative || !a.duration.is_constant() || a.has_conditional_effects()) return std::nullopt;
  std::vector<int> taken;
  for (const int d : a.start_effects.del)
    if (std::ranges::find(a.end_effects.add, d) == a.end_effects.add.end() &&
        ever_added[static_cast<std::size_t>(d)] != 0)
      taken.push_back(d);
  std::vector<int> given;
  for (const int x : a.end_effects.add)
    if (std::ranges::find(a.start_effects.del, x) == a.start_effects.del.end()) given.push_back(x);
  if (taken.size() != 1 || given.size() != 1 || !a.start_effects.add.empty() || !a.end_effects.del.empty())
    return std::nullopt;
  return std::pair{taken.front(), given.front()};
}

}  // namespace

std::optional<LocationGraph> LocationGraph::find(const pddl::GroundTask& task, std::span<const char> one_at_a_time) {
  if (one_at_a_time.empty()) return std::nullopt;
  const std::size_t atoms = task.atom_names.size();
  std::vector<char> ever_added(atoms, 0);
  for (const auto& a : task.actions)
    for (const auto* e : {&a.start_effects, &a.end_effects})
      e->for_each_add([&](int x) { ever_added[static_cast<std::size_t>(x)] = 1; });
  for (const auto& t : task.timed_literals)
    if (t.positive) ever_added[static_cast<std::size_t>(t.atom)] = 1;
  std::vector<int> parent(atoms);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t a = 0; a < task.actions.size(); ++a) {
    if (one_at_a_time[a] == 0) continue;
    if (const auto m = move_atoms(task.actions[a], ever_added))
      parent[static_cast<std::size_t>(find_root(parent, m->first))] = find_root(parent, m->second);
  }
  // The family: a component that moves join, holding an atom true at the start.
  std::vector<int> members(atoms, 0);
  for (std::size_t i = 0; i < atoms; ++i) ++members[static_cast<std::size_t>(find_root(parent, static_cast<int>(i)))];
  std::optional<int> family;
  for (std::size_t i = 0; i < atoms && !family; ++i) {
    const int root = find_root(parent, static_cast<int>(i));
    if (task.initial.atoms[i] && members[static_cast<std::size_t>(root)] > 1) family = root;
  }
  if (!family) return std::nullopt;

  LocationGraph g;
  g.place_of_atom_.assign(atoms, -1);
  for (std::size_t i = 0; i < atoms; ++i)
    if (find_root(parent, static_cast<int>(i)) == *family) {
      g.place_of_atom_[i] = static_cast<int>(g.atoms_.size());
      g.atoms_.push_back(static_cast<int>(i));
    }
  const std::size_t n = g.atoms_.size();
  if (n > kMaxPlaces) return std::nullopt;
  // Exactly one place at the start, and no timed literal moves the agent.
  const auto here =
      std::ranges::count_if(g.atoms_, [&](int x) { return task.initial.atoms[static_cast<std::size_t>(x)]; });
  if (here != 1) return std::nullopt;
  for (const auto& t : task.timed_literals)
    if (g.place_of_atom_[static_cast<std::size_t>(t.atom)] >= 0) return std::nullopt;

  g.move_to_.assign(task.actions.size(), -1);
  g.travel_.assign(n * n, kUnreachable);
  for (std::size_t p = 0; p < n; ++p) g.travel_[p * n + p] = 0.0;
  for (std::size_t a = 0; a < task.actions.size(); ++a) {
    const auto& action = task.actions[a];
    const auto in_family = [&](int x) { return g.place_of_atom_[static_cast<std::size_t>(x)] >= 0; };
    bool touches = false;
    for (const auto* e : {&action.start_effects, &action.end_effects}) {
      const auto touch = [&](int x) { touches = touches || in_family(x); };
      e->for_each_add(touch);
      e->for_each_delete(touch);
    }
    if (!touches) continue;
    // Whatever changes the place must be a move of the agent, which needs
    // the place it leaves.
    const auto m = move_atoms(action, ever_added);
    const bool needs_from = m && std::ranges::any_of(action.at_start.literals, [&](const pddl::Literal& l) {
                              return l.positive && l.atom == m->first;
                            });
    if (one_at_a_time[a] == 0 || !m || !in_family(m->first) || !in_family(m->second) || !needs_from)
      return std::nullopt;
    const auto from = static_cast<std::size_t>(g.place_of_atom_[static_cast<std::size_t>(m->first)]);
    const auto to = static_cast<std::size_t>(g.place_of_atom_[static_cast<std::size_t>(m->second)]);
    g.move_to_[a] = static_cast<int>(to);
    g.travel_[from * n + to] = std::min(g.travel_[from * n + to], action.duration.value);
  }
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        g.travel_[i * n + j] = std::min(g.travel_[i * n + j], g.travel_[i * n + k] + g.travel_[k * n + j]);
  return g;
}

int LocationGraph::where(const pddl::State& state, std::span<const ScheduledEnd> pending) const {
  for (std::size_t p = 0; p < atoms_.size(); ++p)
    if (state.atoms[static_cast<std::size_t>(atoms_[p])]) return static_cast<int>(p);
  for (const auto& e : pending)
    if (is_move(e.action)) return move_destination(e.action);
  return -1;
}

}  // namespace mba::planner
