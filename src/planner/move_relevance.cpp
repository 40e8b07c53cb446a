#include "planner/move_relevance.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace mba::planner {
namespace {

bool same_ratio(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)}); }

// What a move does to each accumulator, per second of its duration: a
// straight move is then also the one that adds least, as it is the fastest.
std::optional<std::map<int, double>> growth_per_second(const pddl::GroundAction& move,
                                                       std::span<const char> read_fluents) {
  std::map<int, double> growth;
  for (const auto* effects : {&move.start_effects, &move.end_effects})
    for (const auto& n : effects->numeric) {
      const bool accumulates = read_fluents[static_cast<std::size_t>(n.fluent)] == 0 &&
                               n.kind == pddl::EffectKind::Increase && n.value.is_constant() && n.value.value >= 0;
      if (!accumulates || growth.contains(n.fluent)) return std::nullopt;
      growth[n.fluent] = n.value.value / move.duration.value;
    }
  return growth;
}

// Whether a move needs only to be where it leaves from with the agent free.
bool needs_only_place_and_agent(const pddl::GroundAction& move, const LocationGraph& places, int group_atom) {
  if (!move.over_all.literals.empty() || !move.at_end.literals.empty()) return false;
  for (const auto* c : {&move.at_start, &move.over_all, &move.at_end})
    if (!c->numeric.empty()) return false;
  return std::ranges::all_of(move.at_start.literals, [&](const pddl::Literal& l) {
    return l.positive && (l.atom == group_atom || places.place_of_atom(l.atom) >= 0);
  });
}

int place_needed_at_start(const pddl::GroundAction& a, const LocationGraph& places) {
  for (const auto& l : a.at_start.literals)
    if (l.positive && places.place_of_atom(l.atom) >= 0) return places.place_of_atom(l.atom);
  return -1;
}

}  // namespace

std::optional<MoveRelevance> MoveRelevance::find(const pddl::GroundTask& task, const LocationGraph& places,
                                                 int group_atom, std::span<const char> read_fluents) {
  if (group_atom < 0) return std::nullopt;
  const std::size_t n = places.size();
  MoveRelevance r(task);
  for (std::size_t p = 0; p < n; ++p) r.place_atoms_.push_back(places.atom_of_place(static_cast<int>(p)));
  r.moves_into_.resize(n);
  std::vector<double> straight(n * n, kUnreachable);
  r.straight_move_.assign(n * n, -1);
  std::optional<std::map<int, double>> growth;
  for (std::size_t a = 0; a < task.actions.size(); ++a) {
    const auto& action = task.actions[a];
    const int from = place_needed_at_start(action, places);
    r.start_place_.push_back(from);
    if (!places.is_move(static_cast<int>(a))) {
      // Every other action needs the agent somewhere: the place the moves before it go to.
      if (from < 0) return std::nullopt;
      Other o;
      for (const auto& l : action.at_start.literals) (l.positive ? o.needs : o.needs_false).push_back(l.atom);
      for (const auto* e : {&action.start_effects, &action.end_effects})
        o.gives.insert(o.gives.end(), e->add.begin(), e->add.end());
      for (const auto* c : {&action.at_start, &action.over_all, &action.at_end})
        for (const auto& l : c->literals)
          if (l.positive && places.place_of_atom(l.atom) >= 0) o.places.push_back(places.place_of_atom(l.atom));
      r.others_.push_back(std::move(o));
      continue;
    }
    if (from < 0 || action.duration.value <= 0.0 || !needs_only_place_and_agent(action, places, group_atom))
      return std::nullopt;
    const auto g = growth_per_second(action, read_fluents);
    if (!g) return std::nullopt;
    if (!growth) growth = g;
    const bool proportional = growth->size() == g->size() && std::ranges::all_of(*g, [&](const auto& fluent_rate) {
                                const auto it = growth->find(fluent_rate.first);
                                return it != growth->end() && same_ratio(it->second, fluent_rate.second);
                              });
    if (!proportional) return std::nullopt;
    const auto to = static_cast<std::size_t>(places.move_destination(static_cast<int>(a)));
    r.moves_into_[to].push_back(static_cast<int>(a));
    const std::size_t link = static_cast<std::size_t>(from) * n + to;
    if (action.duration.value < straight[link]) {
      straight[link] = action.duration.value;
      r.straight_move_[link] = static_cast<int>(a);
    }
  }
  // No detour may be shorter than the straight move: that is what makes detours worthless.
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const double shortest = places.travel(static_cast<int>(i), static_cast<int>(j));
      if (i != j && shortest != kUnreachable && !same_ratio(straight[i * n + j], shortest)) return std::nullopt;
    }

  r.can_become_false_.assign(task.atom_names.size(), 0);
  for (const auto& a : task.actions)
    for (const auto* e : {&a.start_effects, &a.end_effects})
      for (const int x : e->del) r.can_become_false_[static_cast<std::size_t>(x)] = 1;
  for (const auto& t : task.timed_literals)
    if (!t.positive) r.can_become_false_[static_cast<std::size_t>(t.atom)] = 1;
  for (const auto& l : task.goal.literals) {
    if (places.place_of_atom(l.atom) < 0) continue;
    if (!l.positive) return std::nullopt;  // a goal of being away would need a move to anywhere
    r.goal_places_.push_back(places.place_of_atom(l.atom));
  }
  return r;
}

void MoveRelevance::needed_places(const pddl::State& state, std::uint32_t next_til,
                                  std::span<const ScheduledEnd> pending, std::vector<char>& needed) const {
  // What can still become true, over-approximated: what is, what pending
  // ends and later timed literals add, every place, and what the actions
  // that might still apply add, until nothing more comes.
  achievable_.assign(state.atoms.begin(), state.atoms.end());
  for (const int atom : place_atoms_) achievable_[static_cast<std::size_t>(atom)] = 1;
  for (const auto& end : pending)
    for (const int x : task_.actions[static_cast<std::size_t>(end.action)].end_effects.add)
      achievable_[static_cast<std::size_t>(x)] = 1;
  for (std::size_t k = next_til; k < task_.timed_literals.size(); ++k)
    if (task_.timed_literals[k].positive) achievable_[static_cast<std::size_t>(task_.timed_literals[k].atom)] = 1;
  alive_.assign(others_.size(), 0);
  for (bool grew = true; grew;) {
    grew = false;
    for (std::size_t i = 0; i < others_.size(); ++i) {
      const Other& o = others_[i];
      if (alive_[i] != 0) continue;
      const bool can_start =
          std::ranges::all_of(o.needs, [&](int x) { return achievable_[static_cast<std::size_t>(x)] != 0; }) &&
          std::ranges::all_of(o.needs_false, [&](int x) {
            return !state.atoms[static_cast<std::size_t>(x)] || can_become_false_[static_cast<std::size_t>(x)] != 0;
          });
      if (!can_start) continue;
      alive_[i] = 1;
      for (const int x : o.gives) {
        grew = grew || achievable_[static_cast<std::size_t>(x)] == 0;
        achievable_[static_cast<std::size_t>(x)] = 1;
      }
    }
  }
  needed.assign(place_atoms_.size(), 0);
  for (const int p : goal_places_) needed[static_cast<std::size_t>(p)] = 1;
  for (std::size_t i = 0; i < others_.size(); ++i)
    if (alive_[i] != 0)
      for (const int p : others_[i].places) needed[static_cast<std::size_t>(p)] = 1;
}

void MoveRelevance::usable_actions(const pddl::State& state, std::uint32_t next_til,
                                   std::span<const ScheduledEnd> pending, std::vector<char>& usable) const {
  needed_places(state, next_til, pending, needed_);
  usable.assign(task_.actions.size(), 1);
  for (std::size_t p = 0; p < needed_.size(); ++p)
    if (needed_[p] == 0)
      for (const int a : moves_into_[p]) usable[static_cast<std::size_t>(a)] = 0;
}

}  // namespace mba::planner
