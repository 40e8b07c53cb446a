#include "planner/sequential_bound.hpp"

#include <algorithm>
#include <deque>
#include <map>

#include "planner/achievers.hpp"
#include "planner/unit_resources.hpp"

namespace mba::planner {
namespace {

bool has(const std::vector<int>& v, int x) { return std::ranges::find(v, x) != v.end(); }

}  // namespace

SequentialBound::SequentialBound(const pddl::GroundTask& task) : task_(task) {
  // A derived atom has no achiever among the actions: the landmarks below
  // would take it for unreachable. No bound then.
  if (!task.derived_rules.empty()) return;
  // The resource the most actions hold: the agent's.
  const auto resources = find_unit_resources(task);
  const auto largest = std::ranges::max_element(
      resources, [](const UnitResource& a, const UnitResource& b) { return a.actions.size() < b.actions.size(); });
  if (largest == resources.end()) return;
  group_atom_ = largest->atom;
  in_group_.assign(task.actions.size(), 0);
  for (const int a : largest->actions) in_group_[static_cast<std::size_t>(a)] = 1;
  locations_ = LocationGraph::find(task, in_group_);

  std::vector<std::vector<int>> achievers = achievers_by_atom(task);
  std::vector<char> by_til(task.atom_names.size(), 0);
  for (const auto& t : task.timed_literals) by_til[static_cast<std::size_t>(t.atom)] = 1;

  std::map<int, std::size_t> index;  // atom -> landmark
  std::vector<char> used(task.actions.size(), 0);
  std::deque<std::pair<int, int>> open;  // atom, parent landmark (-1: a goal)
  for (const auto& l : task.goal.literals)
    if (l.positive) open.emplace_back(l.atom, -1);
  while (!open.empty()) {
    const auto [atom, parent] = open.front();
    open.pop_front();
    if (const auto it = index.find(atom); it != index.end()) {
      if (parent >= 0 && !has(landmarks_[it->second].parents, parent)) landmarks_[it->second].parents.push_back(parent);
      if (parent < 0) landmarks_[it->second].goal = true;
      continue;
    }
    const auto& by = achievers[static_cast<std::size_t>(atom)];
    if (by.empty() || by_til[static_cast<std::size_t>(atom)] != 0) continue;
    if (!std::ranges::all_of(by, [&](int a) { return in_group_[static_cast<std::size_t>(a)] != 0; })) continue;
    double cheapest = kUnreachable;
    for (const int a : by) {
      const auto& d = task.actions[static_cast<std::size_t>(a)].duration;
      cheapest = std::min(cheapest, d.is_constant() ? d.value : 0.0);
    }
    Landmark lm;
    lm.atom = atom;
    lm.goal = parent < 0;
    lm.cheapest = cheapest;
    if (by.size() == 1) lm.sole_achiever = by.front();
    if (parent >= 0) lm.parents.push_back(parent);
    lm.counted = std::ranges::none_of(by, [&](int a) { return used[static_cast<std::size_t>(a)] != 0; });
    if (lm.counted)
      for (const int a : by) used[static_cast<std::size_t>(a)] = 1;
    const int self = static_cast<int>(landmarks_.size());
    index[atom] = landmarks_.size();
    landmarks_.push_back(std::move(lm));
    // What every achiever needs is needed too.
    std::vector<int> common;
    const auto conditions = [&](int a) {
      std::vector<int> atoms;
      const auto& act = task.actions[static_cast<std::size_t>(a)];
      for (const auto* c : {&act.at_start, &act.over_all, &act.at_end})
        for (const auto& l : c->literals)
          if (l.positive) atoms.push_back(l.atom);
      std::ranges::sort(atoms);
      return atoms;
    };
    common = conditions(by.front());
    for (std::size_t k = 1; k < by.size() && !common.empty(); ++k) {
      const auto other = conditions(by[k]);
      std::vector<int> both;
      std::ranges::set_intersection(common, other, std::back_inserter(both));
      common = std::move(both);
    }
    for (const int c : common) open.emplace_back(c, self);
  }
}

bool SequentialBound::needed(std::size_t i, const pddl::State& state, std::span<const char> arriving,
                             std::vector<signed char>& memo) const {
  if (memo[i] >= 0) return memo[i] != 0;
  memo[i] = 0;  // a cycle counts as not needed: the bound stays admissible
  const Landmark& lm = landmarks_[i];
  const auto atom = static_cast<std::size_t>(lm.atom);
  if (state.atoms[atom] || arriving[atom] != 0) return false;
  bool result = lm.goal;
  for (const int p : lm.parents) {
    if (result) break;
    result = needed(static_cast<std::size_t>(p), state, arriving, memo);
  }
  memo[i] = result ? 1 : 0;
  return result;
}

template <typename Visit>
void SequentialBound::for_each_needed(const pddl::State& state, std::span<const ScheduledEnd> pending,
                                      Visit&& visit) const {
  arriving_.assign(task_.atom_names.size(), 0);
  for (const auto& p : pending)
    task_.actions[static_cast<std::size_t>(p.action)].end_effects.for_each_add(
        [&](int add) { arriving_[static_cast<std::size_t>(add)] = 1; });
  memo_.assign(landmarks_.size(), -1);
  for (std::size_t i = 0; i < landmarks_.size(); ++i)
    if (landmarks_[i].counted && needed(i, state, arriving_, memo_)) visit(landmarks_[i]);
}

double SequentialBound::busy_for(double now, std::span<const ScheduledEnd> pending) const {
  double busy = 0.0;
  for (const auto& p : pending)
    if (!in_group_.empty() && in_group_[static_cast<std::size_t>(p.action)] != 0) busy = std::max(busy, p.time - now);
  return busy;
}

double SequentialBound::estimate(const pddl::State& state, double now, std::span<const ScheduledEnd> pending,
                                 std::vector<int>* required) const {
  if (required != nullptr) required->clear();
  if (landmarks_.empty()) return 0.0;
  double total = busy_for(now, pending);
  for_each_needed(state, pending, [&](const Landmark& lm) {
    total += lm.cheapest;
    if (required != nullptr && lm.sole_achiever >= 0) required->push_back(lm.sole_achiever);
  });
  return total;
}

}  // namespace mba::planner
