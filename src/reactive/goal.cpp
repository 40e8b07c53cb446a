#include "reactive/goal.hpp"

#include <algorithm>

namespace mba::reactive {
namespace {

template <class T>
void add_once(std::vector<T>& to, const T& value) {
  if (std::ranges::find(to, value) == to.end()) to.push_back(value);
}

}  // namespace

pddl::Problem make_problem(const pddl::Domain& domain, const State& state, const std::vector<Goal>& goals,
                           bool at_top_speed) {
  pddl::Problem p;
  p.name = "mba-now";
  p.domain_name = domain.name;
  std::vector<const ProblemPart*> parts{&state.world};
  for (const Goal& g : goals) parts.push_back(&g.part);
  std::vector<TimedFact> timed;
  for (const ProblemPart* part : parts) {
    for (const auto& o : part->objects)
      if (std::ranges::none_of(p.objects, [&](const auto& known) { return known.name == o.name; }))
        p.objects.push_back(o);
    for (const auto& f : part->facts) add_once(p.init, f);
    for (const auto& v : part->fluents) {
      const auto same = std::ranges::find(p.init_values, v.fluent, &pddl::FluentValue::fluent);
      if (same == p.init_values.end()) p.init_values.push_back(v);
    }
    timed.insert(timed.end(), part->timed.begin(), part->timed.end());
    for (const auto& a : part->goal)
      p.goal.children.push_back(pddl::Condition{.kind = pddl::ConditionKind::Atom, .atom = a});
  }
  for (const ProblemPart* part : parts) {
    for (const auto& r : part->retracted) std::erase(p.init, r);
    for (const auto& a : part->adds) {
      const auto same = std::ranges::find(p.init_values, a.fluent, &pddl::FluentValue::fluent);
      if (same == p.init_values.end()) {
        p.init_values.push_back(a);
      } else {
        same->value += a.value;
      }
    }
  }
  if (at_top_speed)
    for (const auto& fast : state.at_top_speed)
      for (auto& v : p.init_values)
        if (v.fluent == fast.fluent) v.value = fast.value;
  // A window already open is open in the initial state; one already closed
  // never opens, and a goal that needs it cannot be met, as it should be.
  std::ranges::stable_sort(timed, {}, &TimedFact::at);
  for (const TimedFact& t : timed) {
    if (t.at > state.time) {
      p.timed_literals.push_back({t.at - state.time, t.atom, t.holds});
    } else if (t.holds) {
      add_once(p.init, t.atom);
    } else {
      std::erase(p.init, t.atom);
      std::erase_if(p.timed_literals, [&](const auto& l) { return l.atom == t.atom; });
    }
  }
  p.metric = state.metric;
  return p;
}

}  // namespace mba::reactive
