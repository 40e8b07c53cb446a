#include "pddl/interference.hpp"

#include <algorithm>

namespace mba::pddl {
namespace {

void normalise(std::vector<int>& v) {
  std::ranges::sort(v);
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

void read_condition(const GroundCondition& c, Footprint& f) {
  c.collect_mentioned(f.reads);
  c.collect_fluents(f.fluents_read);
}

// A (when ...) counts as if it happened, and its condition as read.
void write_effects(const GroundEffects& e, Footprint& f) {
  e.for_each_add([&](int x) { f.adds.push_back(x); });
  e.for_each_delete([&](int x) { f.deletes.push_back(x); });
  e.for_each_numeric([&](const NumericEffect& n) {
    n.value.collect_fluents(f.fluents_read);
    const bool additive = n.kind == EffectKind::Increase || n.kind == EffectKind::Decrease;
    (additive ? f.fluents_added : f.fluents_assigned).push_back(n.fluent);
  });
  for (const auto& c : e.conditional) read_condition(c.condition, f);
}

// Reading a derived atom reads what its rules read.
Footprint finish(const GroundTask& task, Footprint f) {
  task.expand_derived(f.reads);
  for (auto* v : {&f.reads, &f.adds, &f.deletes, &f.fluents_read, &f.fluents_assigned, &f.fluents_added}) normalise(*v);
  return f;
}

bool meets(const std::vector<int>& a, const std::vector<int>& b) {
  auto i = a.begin();
  auto j = b.begin();
  while (i != a.end() && j != b.end()) {
    if (*i == *j) return true;
    if (*i < *j) {
      ++i;
    } else {
      ++j;
    }
  }
  return false;
}

bool one_way(const Footprint& x, const Footprint& y) {
  return meets(x.adds, y.deletes) || meets(x.adds, y.reads) || meets(x.deletes, y.reads) ||
         meets(x.fluents_assigned, y.fluents_read) || meets(x.fluents_added, y.fluents_read) ||
         meets(x.fluents_assigned, y.fluents_assigned) || meets(x.fluents_assigned, y.fluents_added);
}

}  // namespace

Footprint start_footprint(const GroundTask& task, const GroundAction& action) {
  Footprint f;
  read_condition(action.at_start, f);
  action.duration.collect_fluents(f.fluents_read);
  write_effects(action.start_effects, f);
  return finish(task, std::move(f));
}

Footprint end_footprint(const GroundTask& task, const GroundAction& action) {
  Footprint f;
  read_condition(action.at_end, f);
  write_effects(action.end_effects, f);
  return finish(task, std::move(f));
}

Footprint timed_literal_footprint(const GroundTimedLiteral& literal) {
  Footprint f;
  (literal.positive ? f.adds : f.deletes).push_back(literal.atom);
  return f;
}

bool interfere(const Footprint& a, const Footprint& b) { return one_way(a, b) || one_way(b, a); }

}  // namespace mba::pddl
