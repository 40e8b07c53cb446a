#include "planner/unit_resources.hpp"

#include <algorithm>

namespace mba::planner {
namespace {

bool has(const std::vector<int>& v, int x) { return std::ranges::find(v, x) != v.end(); }

bool needs_at_start(const pddl::GroundAction& a, int atom) {
  return std::ranges::any_of(a.at_start.literals, [&](const pddl::Literal& l) { return l.atom == atom && l.positive; });
}

// The atoms an action's conditions or effects mention, each once.
std::vector<int> touched(const pddl::GroundAction& a) {
  std::vector<int> atoms;
  for (const auto* c : {&a.at_start, &a.over_all, &a.at_end}) c->collect_atoms(atoms);
  for (const auto* e : {&a.start_effects, &a.end_effects}) {
    const auto touch = [&](int x) { atoms.push_back(x); };
    e->for_each_add(touch);
    e->for_each_delete(touch);
    for (const auto& c : e->conditional) c.condition.collect_atoms(atoms);
  }
  std::ranges::sort(atoms);
  atoms.erase(std::unique(atoms.begin(), atoms.end()), atoms.end());
  return atoms;
}

bool holds_for_its_duration(const pddl::GroundAction& a, int atom) {
  return a.durative && !a.has_conditional_effects() && needs_at_start(a, atom) && has(a.start_effects.del, atom) &&
         has(a.end_effects.add, atom) && !has(a.start_effects.add, atom) && !has(a.end_effects.del, atom);
}

}  // namespace

std::vector<UnitResource> find_unit_resources(const pddl::GroundTask& task) {
  // One pass over the actions, not one per atom: tasks have thousands of each.
  std::vector<std::vector<int>> touching(task.atom_names.size());
  for (std::size_t i = 0; i < task.actions.size(); ++i)
    for (const int atom : touched(task.actions[i]))
      touching[static_cast<std::size_t>(atom)].push_back(static_cast<int>(i));
  for (const auto& t : task.timed_literals) touching[static_cast<std::size_t>(t.atom)].clear();
  std::vector<UnitResource> resources;
  for (std::size_t atom = 0; atom < touching.size(); ++atom) {
    auto& actions = touching[atom];
    if (actions.empty() || !std::ranges::all_of(actions, [&](int a) {
          return holds_for_its_duration(task.actions[static_cast<std::size_t>(a)], static_cast<int>(atom));
        }))
      continue;
    resources.push_back(UnitResource{static_cast<int>(atom), std::move(actions)});
  }
  return resources;
}

}  // namespace mba::planner
