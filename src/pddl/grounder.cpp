#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>

#include "pddl/ground_task.hpp"
#include "pddl/writer.hpp"

// The grounder: a task's actions, conditions and effects instantiated over
// its objects, keeping only what can change or matter (ground_task.hpp).
namespace mba::pddl {

namespace {

class Grounder {
 public:
  Grounder(const Domain& domain, const Problem& problem, const GroundLimits& limits)
      : domain_(domain), problem_(problem), limits_(limits) {
    for (const auto& a : domain.actions)
      for (const auto& e : a.effects) {
        if (e.kind == EffectKind::Add || e.kind == EffectKind::Delete) {
          changing_predicates_.insert(e.atom.name);
        } else {
          changing_functions_.insert(e.atom.name);
        }
      }
    for (const auto& t : problem.timed_literals) changing_predicates_.insert(t.atom.name);
    for (const auto& r : domain.derived) changing_predicates_.insert(r.head.name);
    for (const auto& a : problem.init) initial_keys_.insert(call_text(a.name, a.args));
    for (const auto& v : problem.init_values) initial_values_[call_text(v.fluent.name, v.fluent.args)] = v.value;
    for (const auto& c : domain.constants) objects_.push_back(c);
    for (const auto& o : problem.objects) objects_.push_back(o);
  }

  GroundTask run() {
    for (const auto& a : domain_.actions) ground_action(a);
    ground_derived_rules();
    const std::vector<std::string> none;
    task_.goal = condition_of(problem_.goal, none, {});
    for (const auto& t : problem_.timed_literals)
      task_.timed_literals.push_back(
          GroundTimedLiteral{t.time, atom_id(call_text(t.atom.name, t.atom.args)), t.positive});
    std::ranges::stable_sort(task_.timed_literals, {}, &GroundTimedLiteral::time);
    if (problem_.metric)
      task_.metric = GroundMetric{problem_.metric->minimize, expression_of(problem_.metric->expression, none, {})};
    task_.initial.atoms.assign(task_.atom_names.size(), false);
    for (std::size_t i = 0; i < task_.atom_names.size(); ++i)
      task_.initial.atoms[i] = initial_keys_.contains(task_.atom_names[i]);
    task_.initial.values.assign(task_.fluent_names.size(), kUndefined);
    for (std::size_t i = 0; i < task_.fluent_names.size(); ++i)
      if (const auto it = initial_values_.find(task_.fluent_names[i]); it != initial_values_.end())
        task_.initial.values[i] = it->second;
    task_.update_derived(task_.initial);
    return std::move(task_);
  }

 private:
  using Binding = std::vector<std::string>;  // parameter index -> object

  // The clock is read once every few thousand bindings: cheap, and still
  // within milliseconds of the deadline.
  void check_limits() {
    if (++bindings_ % 4096 != 0) return;
    if (limits_.stop.stop_requested()) throw GroundingStopped(true);
    if (limits_.deadline && std::chrono::steady_clock::now() > *limits_.deadline) throw GroundingStopped(false);
  }

  void ground_derived_rules() {
    const Strata strata = stratify(domain_.derived);
    for (const auto& r : domain_.derived)
      for_each_binding(r.head.parameters, {}, {}, [&](const std::vector<std::string>& names, const Binding& binding) {
        DerivedRule rule;
        flatten(r.body, true, names, binding, rule.body);
        if (rule.body.never) return;
        rule.head = atom_id(call_text(r.head.name, binding));
        rule.stratum = strata.level.at(r.head.name);
        task_.derived_rules.push_back(std::move(rule));
      });
    std::ranges::stable_sort(task_.derived_rules, {}, &DerivedRule::stratum);
    std::set<int> heads;
    std::map<int, std::vector<int>> direct;
    for (const auto& rule : task_.derived_rules) {
      heads.insert(rule.head);
      rule.body.collect_atoms(direct[rule.head]);
    }
    task_.derived_atoms.assign(heads.begin(), heads.end());
    // Through other derived atoms, to the atoms that actions change.
    for (const int head : heads) {
      std::set<int> reads;
      std::set<int> seen{head};
      std::vector<int> open = direct[head];
      while (!open.empty()) {
        const int atom = open.back();
        open.pop_back();
        if (!heads.contains(atom)) {
          reads.insert(atom);
        } else if (seen.insert(atom).second) {
          open.insert(open.end(), direct[atom].begin(), direct[atom].end());
        }
      }
      task_.derived_reads[head].assign(reads.begin(), reads.end());
    }
  }

  void ground_action(const Action& a) {
    std::vector<std::vector<std::string>> candidates;
    for (const auto& p : a.parameters) {
      auto& list = candidates.emplace_back();
      for (const auto& o : objects_)
        if (domain_.is_subtype(o.type, p.type)) list.push_back(o.name);
    }
    Binding binding(a.parameters.size());
    bind(a, candidates, binding, 0);
  }

  // Static conditions prune as soon as their variables are bound: with 30
  // waypoints, (not (= ?from ?to)) and (connected ?from ?to) keep grounding
  // from instantiating what can never apply.
  void bind(const Action& a, const std::vector<std::vector<std::string>>& candidates, Binding& binding,
            std::size_t index) {
    check_limits();
    if (index == binding.size()) {
      instantiate(a, binding);
      return;
    }
    for (const auto& object : candidates[index]) {
      binding[index] = object;
      if (static_conditions_hold(a, binding, index + 1)) bind(a, candidates, binding, index + 1);
    }
  }

  bool static_conditions_hold(const Action& a, const Binding& binding, std::size_t bound) const {
    for (const auto& c : a.conditions)
      if (!static_holds(c.condition, true, a, binding, bound)) return false;
    return true;
  }

  // False only when a static literal whose arguments are all bound is false.
  bool static_holds(const Condition& c, bool positive, const Action& a, const Binding& binding,
                    std::size_t bound) const {
    switch (c.kind) {
      case ConditionKind::And:
        return std::ranges::all_of(
            c.children, [&](const Condition& child) { return static_holds(child, positive, a, binding, bound); });
      case ConditionKind::Not: return static_holds(c.children[0], !positive, a, binding, bound);
      case ConditionKind::Atom:
      case ConditionKind::Equality: {
        if (c.kind == ConditionKind::Atom && changing_predicates_.contains(c.atom.name)) return true;
        std::vector<std::string> args;
        for (const auto& t : c.atom.args) {
          const auto object = resolve(t, a, binding, bound);
          if (!object) return true;
          args.push_back(*object);
        }
        const bool value = c.kind == ConditionKind::Equality ? args[0] == args[1]
                                                             : initial_keys_.contains(call_text(c.atom.name, args));
        return value == positive;
      }
      case ConditionKind::Compare:
      case ConditionKind::Or:
      case ConditionKind::Imply:
      case ConditionKind::Exists:
      case ConditionKind::Forall: return true;
    }
    return true;
  }

  std::optional<std::string> resolve(const std::string& term, const Action& a, const Binding& binding,
                                     std::size_t bound) const {
    if (term.empty() || term[0] != '?') return term;
    for (std::size_t i = 0; i < a.parameters.size(); ++i)
      if (a.parameters[i].name == term) return i < bound ? std::optional<std::string>(binding[i]) : std::nullopt;
    return std::nullopt;
  }

  std::vector<std::string> args_of(const Atom& atom, const std::vector<std::string>& names,
                                   const Binding& binding) const {
    std::vector<std::string> out;
    for (const auto& t : atom.args) {
      if (!t.empty() && t[0] == '?') {
        // The innermost binding: a quantifier's variable may shadow a parameter.
        std::size_t i = names.size();
        while (i > 0 && names[i - 1] != t) --i;
        out.push_back(binding[i - 1]);
      } else {
        out.push_back(t);
      }
    }
    return out;
  }

  void instantiate(const Action& a, const Binding& binding) {
    std::vector<std::string> names;
    for (const auto& p : a.parameters) names.push_back(p.name);
    GroundAction g;
    g.name = a.name;
    g.args = binding;
    g.durative = a.durative;
    if (a.durative && a.duration_bounds.empty()) g.duration = expression_of(a.duration, names, binding);
    if (a.durative && !a.duration_bounds.empty()) {
      GroundExpression least{.kind = ExprKind::Number, .value = 0.0};
      GroundExpression greatest{.kind = ExprKind::Number, .value = std::numeric_limits<double>::infinity()};
      for (const auto& b : a.duration_bounds)
        (b.comparator == Comparator::GreaterEqual ? least : greatest) = expression_of(b.value, names, binding);
      if (greatest.is_constant() && least.is_constant() && !(greatest.value >= least.value)) return;
      g.duration = least;
      g.duration_bounds.emplace(std::move(least), std::move(greatest));
      task_.durations_at_bounds_only = true;
    }
    for (const auto& c : a.conditions) {
      GroundCondition& target = c.when == TimeSpec::AtStart   ? g.at_start
                                : c.when == TimeSpec::OverAll ? g.over_all
                                                              : g.at_end;
      flatten(c.condition, true, names, binding, target);
    }
    if (g.at_start.never || g.over_all.never || g.at_end.never) return;
    if (g.durative && g.duration.is_constant() && !(g.duration.value >= 0.0)) return;  // never a legal duration
    for (const auto& e : a.effects) {
      GroundEffects& target = e.when == TimeSpec::AtEnd ? g.end_effects : g.start_effects;
      for_each_binding(e.variables, names, binding, [&](const std::vector<std::string>& n, const Binding& b) {
        GroundCondition condition;
        for (const auto& c : e.conditions) flatten(c, true, n, b, condition);
        if (condition.never) return;
        if (condition.always()) {
          add_effect(e, n, b, target.add, target.del, target.numeric);
          return;
        }
        auto& conditional = target.conditional.emplace_back();
        conditional.condition = std::move(condition);
        add_effect(e, n, b, conditional.add, conditional.del, conditional.numeric);
      });
    }
    const bool longest_too =
        g.duration_bounds &&
        !(g.duration_bounds->second.is_constant() && std::isinf(g.duration_bounds->second.value)) && reads_duration(a);
    if (longest_too) {
      GroundAction longest = g;
      longest.duration = g.duration_bounds->second;
      task_.actions.push_back(std::move(longest));
    }
    task_.action_index[g.signature()] = static_cast<int>(task_.actions.size());
    task_.actions.push_back(std::move(g));
  }

  // Whether a condition or an effect of `a` reads ?duration: then which
  // duration the plan picks matters for more than when the action ends.
  static bool reads_duration(const Action& a) {
    const auto in_expression = [](const Expression& e, auto&& self) -> bool {
      if (e.kind == ExprKind::Duration) return true;
      return std::ranges::any_of(e.operands, [&](const Expression& o) { return self(o, self); });
    };
    const auto in_condition = [&](const Condition& c, auto&& self) -> bool {
      if (std::ranges::any_of(c.sides, [&](const Expression& e) { return in_expression(e, in_expression); }))
        return true;
      return std::ranges::any_of(c.children, [&](const Condition& child) { return self(child, self); });
    };
    return std::ranges::any_of(a.conditions,
                               [&](const TimedCondition& c) { return in_condition(c.condition, in_condition); }) ||
           std::ranges::any_of(a.effects, [&](const Effect& e) {
             return in_expression(e.value, in_expression) || std::ranges::any_of(e.conditions, [&](const Condition& c) {
                      return in_condition(c, in_condition);
                    });
           });
  }

  void add_effect(const Effect& e, const std::vector<std::string>& names, const Binding& binding, std::vector<int>& add,
                  std::vector<int>& del, std::vector<NumericEffect>& numeric) {
    if (e.kind == EffectKind::Add || e.kind == EffectKind::Delete) {
      const int id = atom_id(call_text(e.atom.name, args_of(e.atom, names, binding)));
      (e.kind == EffectKind::Add ? add : del).push_back(id);
    } else {
      numeric.push_back(NumericEffect{fluent_id(call_text(e.atom.name, args_of(e.atom, names, binding))), e.kind,
                                      expression_of(e.value, names, binding)});
    }
  }

  GroundCondition condition_of(const Condition& c, const std::vector<std::string>& names, const Binding& binding) {
    GroundCondition out;
    flatten(c, true, names, binding, out);
    return out;
  }

  // Grounds `c` (negated unless `positive`) into `out`, pushing negation
  // inwards (De Morgan): a conjunction adds to `out`, a disjunction becomes
  // one of out.any_of, a quantifier one of those over the objects of its
  // variables' types.
  void flatten(const Condition& c, bool positive, const std::vector<std::string>& names, const Binding& binding,
               GroundCondition& out) {
    const auto alternatives_of = [&](const std::vector<std::pair<const Condition*, bool>>& parts) {
      std::vector<GroundCondition> alternatives;
      for (const auto& [part, polarity] : parts) flatten(*part, polarity, names, binding, alternatives.emplace_back());
      add_disjunction(std::move(alternatives), out);
    };
    const auto each_child = [&](bool polarity) {
      std::vector<std::pair<const Condition*, bool>> parts;
      for (const auto& child : c.children) parts.emplace_back(&child, polarity);
      return parts;
    };
    switch (c.kind) {
      case ConditionKind::And:
      case ConditionKind::Or:
        // A conjunction, or a negated disjunction, adds its parts; the others are disjunctions.
        if ((c.kind == ConditionKind::And) == positive) {
          for (const auto& child : c.children) flatten(child, positive, names, binding, out);
        } else {
          alternatives_of(each_child(positive));
        }
        return;
      case ConditionKind::Imply:
        // (imply a b) is (or (not a) b); negated, (and a (not b)).
        if (positive) {
          alternatives_of({{&c.children[0], false}, {&c.children[1], true}});
        } else {
          flatten(c.children[0], true, names, binding, out);
          flatten(c.children[1], false, names, binding, out);
        }
        return;
      case ConditionKind::Exists:
      case ConditionKind::Forall: {
        // A universal (or a negated existential) adds its body for every
        // object; the others are disjunctions over the objects.
        const bool conjunction = (c.kind == ConditionKind::Forall) == positive;
        std::vector<GroundCondition> alternatives;
        for_each_binding(c.variables, names, binding, [&](const std::vector<std::string>& n, const Binding& b) {
          flatten(c.children[0], positive, n, b, conjunction ? out : alternatives.emplace_back());
        });
        if (!conjunction) add_disjunction(std::move(alternatives), out);
        return;
      }
      case ConditionKind::Not: flatten(c.children[0], !positive, names, binding, out); return;
      case ConditionKind::Equality: {
        const auto args = args_of(c.atom, names, binding);
        if ((args[0] == args[1]) != positive) out.never = true;
        return;
      }
      case ConditionKind::Atom: {
        const std::string key = call_text(c.atom.name, args_of(c.atom, names, binding));
        if (!changing_predicates_.contains(c.atom.name)) {
          if (initial_keys_.contains(key) != positive) out.never = true;
          return;
        }
        out.literals.push_back(Literal{atom_id(key), positive});
        return;
      }
      case ConditionKind::Compare: {
        NumericCondition n{c.comparator, !positive, expression_of(c.sides[0], names, binding),
                           expression_of(c.sides[1], names, binding)};
        if (n.left.is_constant() && n.right.is_constant()) {
          if (!n.holds({})) out.never = true;
          return;
        }
        out.numeric.push_back(std::move(n));
        return;
      }
    }
  }

  // Calls `body` with `names` and `binding` extended by each assignment of
  // objects to `variables` (of their types).
  template <typename Body>
  void for_each_binding(const std::vector<TypedName>& variables, std::vector<std::string> names, Binding binding,
                        Body&& body, std::size_t index = 0) {
    check_limits();
    if (index == variables.size()) {
      body(names, binding);
      return;
    }
    names.push_back(variables[index].name);
    binding.emplace_back();
    for (const auto& o : objects_) {
      if (!domain_.is_subtype(o.type, variables[index].type)) continue;
      binding.back() = o.name;
      for_each_binding(variables, names, binding, body, index + 1);
    }
  }

  // One of `alternatives` must hold: those a static fact makes false are
  // dropped, one that always holds makes the whole always hold, a single
  // one is simply part of the conjunction.
  static void add_disjunction(std::vector<GroundCondition> alternatives, GroundCondition& out) {
    const auto mention = [&](const GroundCondition& a) { a.collect_mentioned(out.mentioned); };
    for (const auto& a : alternatives)
      if (a.never) mention(a);
    std::erase_if(alternatives, [](const GroundCondition& a) { return a.never; });
    if (std::ranges::any_of(alternatives, &GroundCondition::always)) {
      std::ranges::for_each(alternatives, mention);
      return;
    }
    if (alternatives.empty()) {
      out.never = true;
    } else if (alternatives.size() == 1) {
      auto& only = alternatives.front();
      out.literals.insert(out.literals.end(), only.literals.begin(), only.literals.end());
      out.mentioned.insert(out.mentioned.end(), only.mentioned.begin(), only.mentioned.end());
      std::ranges::move(only.numeric, std::back_inserter(out.numeric));
      std::ranges::move(only.any_of, std::back_inserter(out.any_of));
    } else {
      out.any_of.push_back(std::move(alternatives));
    }
  }

  GroundExpression expression_of(const Expression& e, const std::vector<std::string>& names, const Binding& binding) {
    GroundExpression g;
    g.kind = e.kind;
    g.value = e.value;
    if (e.kind == ExprKind::Fluent) {
      const std::string key = call_text(e.fluent.name, args_of(e.fluent, names, binding));
      if (!changing_functions_.contains(e.fluent.name)) {
        const auto it = initial_values_.find(key);
        return GroundExpression{.kind = ExprKind::Number,
                                .value = it == initial_values_.end() ? kUndefined : it->second};
      }
      g.fluent = fluent_id(key);
      return g;
    }
    bool constant = !e.operands.empty();
    for (const auto& o : e.operands) {
      g.operands.push_back(expression_of(o, names, binding));
      constant = constant && g.operands.back().is_constant();
    }
    if (constant) return GroundExpression{.kind = ExprKind::Number, .value = g.evaluate({})};
    return g;
  }

  int atom_id(const std::string& key) { return intern(key, atoms_, task_.atom_names); }
  int fluent_id(const std::string& key) { return intern(key, fluents_, task_.fluent_names); }

  static int intern(const std::string& key, std::map<std::string, int, std::less<>>& index,
                    std::vector<std::string>& names) {
    const auto [it, inserted] = index.try_emplace(key, static_cast<int>(names.size()));
    if (inserted) names.push_back(key);
    return it->second;
  }

  const Domain& domain_;
  const Problem& problem_;
  const GroundLimits& limits_;
  std::uint64_t bindings_ = 0;
  std::vector<TypedName> objects_;
  std::set<std::string, std::less<>> changing_predicates_;
  std::set<std::string, std::less<>> changing_functions_;
  std::set<std::string, std::less<>> initial_keys_;
  std::map<std::string, double, std::less<>> initial_values_;
  std::map<std::string, int, std::less<>> atoms_;
  std::map<std::string, int, std::less<>> fluents_;
  GroundTask task_;
};

}  // namespace

GroundTask ground(const Domain& domain, const Problem& problem, const GroundLimits& limits) {
  return Grounder(domain, problem, limits).run();
}

}  // namespace mba::pddl
