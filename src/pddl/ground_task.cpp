#include "pddl/ground_task.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "pddl/writer.hpp"

namespace mba::pddl {

double GroundExpression::evaluate(std::span<const double> values, double duration, double total_time) const {
  switch (kind) {
    case ExprKind::Number: return value;
    case ExprKind::Fluent: return values[static_cast<std::size_t>(fluent)];
    case ExprKind::Duration: return duration;
    case ExprKind::TotalTime: return total_time;
    case ExprKind::Neg: return -operands[0].evaluate(values, duration, total_time);
    case ExprKind::Add:
      return operands[0].evaluate(values, duration, total_time) + operands[1].evaluate(values, duration, total_time);
    case ExprKind::Sub:
      return operands[0].evaluate(values, duration, total_time) - operands[1].evaluate(values, duration, total_time);
    case ExprKind::Mul:
      return operands[0].evaluate(values, duration, total_time) * operands[1].evaluate(values, duration, total_time);
    case ExprKind::Div: {
      const double divisor = operands[1].evaluate(values, duration, total_time);
      // Division by zero leaves the value undefined, as VAL has it.
      return divisor == 0.0 ? kUndefined : operands[0].evaluate(values, duration, total_time) / divisor;
    }
  }
  return kUndefined;
}

void GroundExpression::collect_fluents(std::vector<int>& out) const {
  if (kind == ExprKind::Fluent) out.push_back(fluent);
  for (const auto& o : operands) o.collect_fluents(out);
}

namespace {

bool compare(Comparator c, double left, double right) {
  switch (c) {
    case Comparator::Less: return left < right;
    case Comparator::LessEqual: return left <= right;
    case Comparator::Equal: return left == right;
    case Comparator::GreaterEqual: return left >= right;
    case Comparator::Greater: return left > right;
  }
  return false;
}

}  // namespace

bool NumericCondition::holds(std::span<const double> values, double duration) const {
  const double l = left.evaluate(values, duration);
  const double r = right.evaluate(values, duration);
  if (std::isnan(l) || std::isnan(r)) return false;  // undefined: neither true nor its negation
  return compare(comparator, l, r) != negated;
}

bool GroundCondition::holds(const State& state, double duration) const {
  if (never) return false;
  for (const auto& l : literals)
    if (state.atoms[static_cast<std::size_t>(l.atom)] != l.positive) return false;
  for (const auto& n : numeric)
    if (!n.holds(state.values, duration)) return false;
  for (const auto& alternatives : any_of)
    if (std::ranges::none_of(alternatives, [&](const GroundCondition& c) { return c.holds(state, duration); }))
      return false;
  return true;
}

void GroundCondition::collect_fluents(std::vector<int>& out) const {
  for (const auto& n : numeric) {
    n.left.collect_fluents(out);
    n.right.collect_fluents(out);
  }
  for (const auto& alternatives : any_of)
    for (const auto& c : alternatives) c.collect_fluents(out);
}

void GroundCondition::collect_atoms(std::vector<int>& out) const {
  for (const auto& l : literals) out.push_back(l.atom);
  for (const auto& alternatives : any_of)
    for (const auto& c : alternatives) c.collect_atoms(out);
}

namespace {

struct NewValue {
  int fluent = -1;
  double value = kUndefined;
  bool additive = false;  // `value` is added to the fluent, with the other additions
};

// What numeric effect `e` does on `state`: increases and decreases add up,
// as VAL has it, so that two (when ...) that each add 1 add 2. The value is
// NaN where it reads an undefined fluent.
NewValue new_value(const NumericEffect& e, const State& state, double duration) {
  const double current = state.values[static_cast<std::size_t>(e.fluent)];
  const double v = e.value.evaluate(state.values, duration);
  switch (e.kind) {
    case EffectKind::Assign: return {e.fluent, v};
    case EffectKind::Increase: return {e.fluent, std::isnan(current) ? kUndefined : v, true};
    case EffectKind::Decrease: return {e.fluent, std::isnan(current) ? kUndefined : -v, true};
    case EffectKind::ScaleUp: return {e.fluent, current * v};
    case EffectKind::ScaleDown: return {e.fluent, v == 0.0 ? kUndefined : current / v};
    case EffectKind::Add:
    case EffectKind::Delete: break;
  }
  return {};
}

}  // namespace

void GroundCondition::collect_mentioned(std::vector<int>& out) const {
  for (const auto& l : literals) out.push_back(l.atom);
  out.insert(out.end(), mentioned.begin(), mentioned.end());
  for (const auto& alternatives : any_of)
    for (const auto& c : alternatives) c.collect_mentioned(out);
}

bool GroundEffects::apply(State& state, double duration) const {
  std::vector<const ConditionalEffect*> firing;
  for (const auto& c : conditional)
    if (c.condition.holds(state, duration)) firing.push_back(&c);
  std::vector<NewValue> updated;
  updated.reserve(numeric.size());
  const auto compute = [&](const std::vector<NumericEffect>& effects) {
    for (const auto& e : effects) {
      updated.push_back(new_value(e, state, duration));
      if (std::isnan(updated.back().value)) return false;
    }
    return true;
  };
  if (!compute(numeric)) return false;
  for (const auto* c : firing)
    if (!compute(c->numeric)) return false;
  const auto set = [&](const std::vector<int>& atoms, bool value) {
    for (const int a : atoms) state.atoms[static_cast<std::size_t>(a)] = value;
  };
  set(del, false);
  for (const auto* c : firing) set(c->del, false);
  set(add, true);
  for (const auto* c : firing) set(c->add, true);
  for (const auto& u : updated)
    if (!u.additive) state.values[static_cast<std::size_t>(u.fluent)] = u.value;
  for (const auto& u : updated)
    if (u.additive) state.values[static_cast<std::size_t>(u.fluent)] += u.value;
  return true;
}

void GroundTask::update_derived(State& state) const {
  if (derived_rules.empty()) return;
  for (const int a : derived_atoms) state.atoms[static_cast<std::size_t>(a)] = false;
  for (std::size_t begin = 0; begin < derived_rules.size();) {
    std::size_t end = begin;
    while (end < derived_rules.size() && derived_rules[end].stratum == derived_rules[begin].stratum) ++end;
    for (bool grew = true; grew;) {
      grew = false;
      for (std::size_t r = begin; r < end; ++r) {
        const auto head = static_cast<std::size_t>(derived_rules[r].head);
        if (state.atoms[head] || !derived_rules[r].body.holds(state)) continue;
        state.atoms[head] = true;
        grew = true;
      }
    }
    begin = end;
  }
}

void GroundTask::expand_derived(std::vector<int>& atoms) const {
  if (derived_reads.empty()) return;
  const std::size_t n = atoms.size();
  for (std::size_t i = 0; i < n; ++i)
    if (const auto it = derived_reads.find(atoms[i]); it != derived_reads.end())
      atoms.insert(atoms.end(), it->second.begin(), it->second.end());
}

std::string GroundAction::signature() const { return call_text(name, args); }

std::optional<int> GroundTask::find_action(const std::string& name, const std::vector<std::string>& args) const {
  const auto it = action_index.find(call_text(name, args));
  if (it == action_index.end()) return std::nullopt;
  return it->second;
}

void GroundTask::remove_unreachable_actions() {
  std::vector<char> reached(atom_names.size(), 0);
  for (std::size_t i = 0; i < reached.size(); ++i) reached[i] = initial.atoms[i] ? 1 : 0;
  for (const auto& t : timed_literals)
    if (t.positive) reached[static_cast<std::size_t>(t.atom)] = 1;
  const auto needs = [](const GroundAction& a, auto&& holds) {
    for (const auto* c : {&a.at_start, &a.over_all, &a.at_end})
      for (const auto& l : c->literals)
        if (l.positive && !holds(l.atom)) return false;
    return true;
  };
  std::vector<char> usable(actions.size(), 0);
  for (bool grew = true; grew;) {
    grew = false;
    for (std::size_t a = 0; a < actions.size(); ++a) {
      if (usable[a] != 0 || actions[a].at_start.never || actions[a].over_all.never || actions[a].at_end.never ||
          !needs(actions[a], [&](int atom) { return reached[static_cast<std::size_t>(atom)] != 0; }))
        continue;
      usable[a] = 1;
      for (const auto* e : {&actions[a].start_effects, &actions[a].end_effects})
        e->for_each_add([&](int x) {
          if (reached[static_cast<std::size_t>(x)] == 0) {
            reached[static_cast<std::size_t>(x)] = 1;
            grew = true;
          }
        });
    }
    for (const auto& rule : derived_rules) {
      if (reached[static_cast<std::size_t>(rule.head)] != 0) continue;
      if (std::ranges::all_of(rule.body.literals, [&](const Literal& l) {
            return !l.positive || reached[static_cast<std::size_t>(l.atom)] != 0;
          })) {
        reached[static_cast<std::size_t>(rule.head)] = 1;
        grew = true;
      }
    }
  }
  std::vector<GroundAction> kept;
  action_index.clear();
  for (std::size_t a = 0; a < actions.size(); ++a) {
    if (usable[a] == 0) continue;
    action_index[actions[a].signature()] = static_cast<int>(kept.size());
    kept.push_back(std::move(actions[a]));
  }
  actions = std::move(kept);
}

std::vector<char> GroundTask::clock_atoms() const {
  std::vector<char> only_timed(atom_names.size(), 0);
  for (const auto& t : timed_literals) only_timed[static_cast<std::size_t>(t.atom)] = 1;
  for (const auto& a : actions)
    for (const auto* effects : {&a.start_effects, &a.end_effects}) {
      const auto changed = [&](int x) { only_timed[static_cast<std::size_t>(x)] = 0; };
      effects->for_each_add(changed);
      effects->for_each_delete(changed);
    }
  return only_timed;
}

std::string GroundTask::first_unmet(const GroundCondition& condition, const State& state, double duration) const {
  if (condition.never) return "a condition on facts that never change";
  for (const auto& l : condition.literals)
    if (state.atoms[static_cast<std::size_t>(l.atom)] != l.positive)
      return l.positive ? atom_names[static_cast<std::size_t>(l.atom)]
                        : fmt::format("(not {})", atom_names[static_cast<std::size_t>(l.atom)]);
  for (const auto& n : condition.numeric) {
    if (n.holds(state.values, duration)) continue;
    std::vector<int> fluents;
    n.left.collect_fluents(fluents);
    n.right.collect_fluents(fluents);
    std::string values;
    for (const int f : fluents)
      values +=
          fmt::format(" {}={}", fluent_names[static_cast<std::size_t>(f)], state.values[static_cast<std::size_t>(f)]);
    return fmt::format("a numeric condition{}{}", n.negated ? " (negated)" : "",
                       values.empty() ? "" : " with" + values);
  }
  for (const auto& alternatives : condition.any_of) {
    if (std::ranges::any_of(alternatives, [&](const GroundCondition& c) { return c.holds(state, duration); })) continue;
    std::string unmet;
    for (const auto& c : alternatives) unmet += (unmet.empty() ? "" : " or ") + first_unmet(c, state, duration);
    return fmt::format("one of {} alternatives (unmet: {})", alternatives.size(), unmet);
  }
  return "";
}

}  // namespace mba::pddl
