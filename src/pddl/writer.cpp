#include "pddl/writer.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <array>
#include <charconv>

namespace mba::pddl {
namespace {

std::string typed_list(const std::vector<TypedName>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!out.empty()) out += ' ';
    out += names[i].name;
    // Group runs of one type: "p1 p2 - waypoint".
    if (i + 1 == names.size() || names[i + 1].type != names[i].type) out += " - " + names[i].type;
  }
  return out;
}

std::string skeleton(const Skeleton& s) {
  return s.parameters.empty() ? fmt::format("({})", s.name) : fmt::format("({} {})", s.name, typed_list(s.parameters));
}

const char* comparator_text(Comparator c) {
  switch (c) {
    case Comparator::Less: return "<";
    case Comparator::LessEqual: return "<=";
    case Comparator::Equal: return "=";
    case Comparator::GreaterEqual: return ">=";
    case Comparator::Greater: return ">";
  }
  return "=";
}

const char* effect_text(EffectKind k) {
  switch (k) {
    case EffectKind::Assign: return "assign";
    case EffectKind::Increase: return "increase";
    case EffectKind::Decrease: return "decrease";
    case EffectKind::ScaleUp: return "scale-up";
    case EffectKind::ScaleDown: return "scale-down";
    case EffectKind::Add:
    case EffectKind::Delete: break;
  }
  return "";
}

const char* time_text(TimeSpec t) {
  switch (t) {
    case TimeSpec::AtStart: return "at start";
    case TimeSpec::OverAll: return "over all";
    case TimeSpec::AtEnd: return "at end";
  }
  return "";
}

std::string simple_effect(const Effect& e) {
  switch (e.kind) {
    case EffectKind::Add: return write_atom(e.atom);
    case EffectKind::Delete: return fmt::format("(not {})", write_atom(e.atom));
    default: return fmt::format("({} {} {})", effect_text(e.kind), write_atom(e.atom), write_expression(e.value));
  }
}

// The effect with its time (in a durative action), its (when ...) and its
// (forall ...), in the form the parser reads back to the same Effect.
std::string effect(const Effect& e, bool durative) {
  const auto timed = [&](const std::string& text) {
    return durative ? fmt::format("({} {})", time_text(e.when), text) : text;
  };
  std::string out = timed(simple_effect(e));
  if (!e.conditions.empty()) {
    std::vector<std::string> conditions;
    for (const auto& c : e.conditions) conditions.push_back(timed(write_condition(c)));
    // A lone conjunction keeps an (and ...) around it: the parser reads a
    // (when (and ...)) as its conjuncts.
    const bool lone = conditions.size() == 1 && (durative || e.conditions.front().kind != ConditionKind::And);
    out = lone ? fmt::format("(when {} {})", conditions.front(), out)
               : fmt::format("(when (and {}) {})", fmt::join(conditions, " "), out);
  }
  if (!e.variables.empty()) out = fmt::format("(forall ({}) {})", typed_list(e.variables), out);
  return out;
}

std::string action(const Action& a) {
  std::string out = fmt::format("  ({} {}\n    :parameters ({})\n", a.durative ? ":durative-action" : ":action", a.name,
                                typed_list(a.parameters));
  if (a.durative) {
    if (a.duration_bounds.empty()) {
      out += fmt::format("    :duration (= ?duration {})\n", write_expression(a.duration));
    } else {
      std::vector<std::string> bounds;
      for (const auto& b : a.duration_bounds)
        bounds.push_back(fmt::format("({} ?duration {})", comparator_text(b.comparator), write_expression(b.value)));
      out += bounds.size() == 1 ? fmt::format("    :duration {}\n", bounds.front())
                                : fmt::format("    :duration (and {})\n", fmt::join(bounds, " "));
    }
    out += "    :condition (and";
    for (const auto& c : a.conditions)
      out += fmt::format("\n      ({} {})", time_text(c.when), write_condition(c.condition));
    out += ")\n    :effect (and";
    for (const auto& e : a.effects) out += "\n      " + effect(e, true);
    out += "))\n";
    return out;
  }
  out += "    :precondition (and";
  for (const auto& c : a.conditions) out += "\n      " + write_condition(c.condition);
  out += ")\n    :effect (and";
  for (const auto& e : a.effects) out += "\n      " + effect(e, false);
  out += "))\n";
  return out;
}

std::string requirements(const std::vector<std::string>& flags) {
  if (flags.empty()) return {};
  std::string out = "  (:requirements";
  for (const auto& f : flags) out += " " + f;
  return out + ")\n";
}

}  // namespace

std::string write_number(double value) {
  // The shortest text that reads back to the same double, without an
  // exponent: PDDL has none, and VAL's reader (OPTIC's, POPF's) refuses 1e-04.
  std::array<char, 400> buffer{};  // the longest fixed form of a double (4.9e-324) fits
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, std::chars_format::fixed);
  return std::string(buffer.data(), result.ptr);
}

std::string write_atom(const Atom& atom) { return call_text(atom.name, atom.args); }

std::string write_expression(const Expression& e) {
  switch (e.kind) {
    case ExprKind::Number: return write_number(e.value);
    case ExprKind::Fluent: return write_atom(e.fluent);
    case ExprKind::Duration: return "?duration";
    case ExprKind::TotalTime: return "(total-time)";
    case ExprKind::Neg: return fmt::format("(- {})", write_expression(e.operands[0]));
    case ExprKind::Add:
    case ExprKind::Sub:
    case ExprKind::Mul:
    case ExprKind::Div: {
      static constexpr std::array<char, 4> ops = {'+', '-', '*', '/'};
      const char op = ops[static_cast<std::size_t>(e.kind) - static_cast<std::size_t>(ExprKind::Add)];
      return fmt::format("({} {} {})", op, write_expression(e.operands[0]), write_expression(e.operands[1]));
    }
  }
  return "";
}

std::string write_condition(const Condition& c) {
  const auto with_children = [&c](std::string out) {
    for (const auto& child : c.children) {
      out += ' ';
      out += write_condition(child);
    }
    return out + ')';
  };
  switch (c.kind) {
    case ConditionKind::And: return with_children("(and");
    case ConditionKind::Or: return with_children("(or");
    case ConditionKind::Imply: return with_children("(imply");
    case ConditionKind::Exists: return with_children(fmt::format("(exists ({})", typed_list(c.variables)));
    case ConditionKind::Forall: return with_children(fmt::format("(forall ({})", typed_list(c.variables)));
    case ConditionKind::Atom: return write_atom(c.atom);
    case ConditionKind::Not: return fmt::format("(not {})", write_condition(c.children[0]));
    case ConditionKind::Equality: return fmt::format("(= {} {})", c.atom.args[0], c.atom.args[1]);
    case ConditionKind::Compare:
      return fmt::format("({} {} {})", comparator_text(c.comparator), write_expression(c.sides[0]),
                         write_expression(c.sides[1]));
  }
  return "";
}

std::string write_domain(const Domain& d) {
  std::string out = fmt::format("(define (domain {})\n", d.name);
  out += requirements(d.requirements);
  if (!d.types.empty()) out += fmt::format("  (:types {})\n", typed_list(d.types));
  if (!d.constants.empty()) out += fmt::format("  (:constants {})\n", typed_list(d.constants));
  if (!d.predicates.empty()) {
    out += "  (:predicates";
    for (const auto& p : d.predicates) out += "\n    " + skeleton(p);
    out += ")\n";
  }
  if (!d.functions.empty()) {
    out += "  (:functions";
    for (const auto& f : d.functions) out += "\n    " + skeleton(f);
    out += ")\n";
  }
  for (const auto& r : d.derived)
    out += fmt::format("  (:derived {}\n    {})\n", skeleton(r.head), write_condition(r.body));
  for (const auto& a : d.actions) out += action(a);
  return out + ")\n";
}

std::string write_problem(const Problem& p) {
  std::string out = fmt::format("(define (problem {})\n  (:domain {})\n", p.name, p.domain_name);
  out += requirements(p.requirements);
  if (!p.objects.empty()) out += fmt::format("  (:objects {})\n", typed_list(p.objects));
  out += "  (:init";
  for (const auto& a : p.init) out += "\n    " + write_atom(a);
  for (const auto& v : p.init_values)
    out += fmt::format("\n    (= {} {})", write_atom(v.fluent), write_number(v.value));
  for (const auto& t : p.timed_literals)
    out += fmt::format("\n    (at {} {})", write_number(t.time),
                       t.positive ? write_atom(t.atom) : fmt::format("(not {})", write_atom(t.atom)));
  out += ")\n";
  out += fmt::format("  (:goal {})\n", write_condition(p.goal));
  if (p.metric)
    out += fmt::format("  (:metric {} {})\n", p.metric->minimize ? "minimize" : "maximize",
                       write_expression(p.metric->expression));
  return out + ")\n";
}

}  // namespace mba::pddl
