#include "pddl/negation_compilation.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <string>

namespace mba::pddl {
namespace {

using Complements = std::map<std::string, std::string>;  // P -> not-P

void collect_negated(const Condition& c, std::set<std::string>& out) {
  if (c.kind == ConditionKind::Not && c.children.front().kind == ConditionKind::Atom) {
    out.insert(c.children.front().atom.name);
    return;
  }
  for (const Condition& child : c.children) collect_negated(child, out);
}

void rewrite(Condition& c, const Complements& complements) {
  if (c.kind == ConditionKind::Not && c.children.front().kind == ConditionKind::Atom) {
    const auto it = complements.find(c.children.front().atom.name);
    if (it == complements.end()) return;
    Atom complement{it->second, c.children.front().atom.args};
    c = Condition{.kind = ConditionKind::Atom, .atom = std::move(complement)};
    return;
  }
  for (Condition& child : c.children) rewrite(child, complements);
}

// Every tuple of objects whose types fit the parameters, in order.
std::vector<std::vector<std::string>> tuples(const Domain& domain, const std::vector<TypedName>& objects,
                                             const std::vector<TypedName>& parameters) {
  std::vector<std::vector<std::string>> out{{}};
  for (const TypedName& p : parameters) {
    std::vector<std::vector<std::string>> longer;
    for (const auto& prefix : out)
      for (const TypedName& o : objects) {
        if (!domain.is_subtype(o.type, p.type)) continue;
        auto t = prefix;
        t.push_back(o.name);
        longer.push_back(std::move(t));
      }
    out = std::move(longer);
  }
  return out;
}

}  // namespace

DomainAndProblem compile_negative_conditions(const Domain& domain, const Problem& problem) {
  std::set<std::string> negated;
  for (const Action& a : domain.actions) {
    for (const TimedCondition& c : a.conditions) collect_negated(c.condition, negated);
    for (const Effect& e : a.effects)
      for (const Condition& c : e.conditions) collect_negated(c, negated);
  }
  collect_negated(problem.goal, negated);
  for (const DerivedPredicate& r : domain.derived) collect_negated(r.body, negated);
  // A derived predicate's negation is its rules' business: no effect could
  // keep a complement of it up to date.
  for (const DerivedPredicate& r : domain.derived) negated.erase(r.head.name);

  DomainAndProblem out{domain, problem};
  if (negated.empty()) return out;
  Complements complements;
  for (const std::string& p : negated) {
    std::string name = "not-" + p;
    while (std::ranges::find(domain.predicates, name, &Skeleton::name) != domain.predicates.end()) name = "not-" + name;
    complements[p] = name;
    const auto skeleton = std::ranges::find(domain.predicates, p, &Skeleton::name);
    out.domain.predicates.push_back({name, skeleton->parameters});
  }
  std::erase(out.domain.requirements, std::string{":negative-preconditions"});

  for (Action& a : out.domain.actions) {
    for (TimedCondition& c : a.conditions) rewrite(c.condition, complements);
    std::vector<Effect> effects;
    for (Effect e : a.effects) {
      for (Condition& c : e.conditions) rewrite(c, complements);
      effects.push_back(e);
      const auto it = complements.find(e.atom.name);
      if (it == complements.end() || (e.kind != EffectKind::Add && e.kind != EffectKind::Delete)) continue;
      // The complement changes with the atom: under the same forall and when.
      e.kind = e.kind == EffectKind::Add ? EffectKind::Delete : EffectKind::Add;
      e.atom = Atom{it->second, e.atom.args};
      effects.push_back(std::move(e));
    }
    a.effects = std::move(effects);
  }
  rewrite(out.problem.goal, complements);
  for (DerivedPredicate& r : out.domain.derived) rewrite(r.body, complements);

  std::vector<TypedName> objects = domain.constants;
  objects.insert(objects.end(), problem.objects.begin(), problem.objects.end());
  std::set<std::string> initially;
  for (const Atom& a : problem.init) initially.insert(call_text(a.name, a.args));
  for (const auto& [p, complement] : complements) {
    const auto skeleton = std::ranges::find(domain.predicates, p, &Skeleton::name);
    for (auto& args : tuples(domain, objects, skeleton->parameters))
      if (!initially.contains(call_text(p, args))) out.problem.init.push_back({complement, std::move(args)});
  }
  for (const TimedLiteral& t : problem.timed_literals) {
    const auto it = complements.find(t.atom.name);
    if (it != complements.end()) out.problem.timed_literals.push_back({t.time, {it->second, t.atom.args}, !t.positive});
  }
  std::ranges::stable_sort(out.problem.timed_literals, {}, &TimedLiteral::time);
  return out;
}

}  // namespace mba::pddl
