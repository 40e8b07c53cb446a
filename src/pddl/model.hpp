#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace mba::pddl {

// The lifted PDDL 2.2 model the parser produces and the writer prints. It is
// plain data: every struct compares by value, which is what a round trip
// (parse, write, parse) is checked with. Names are lower-case.

struct TypedName {
  std::string name;
  std::string type = "object";
  bool operator==(const TypedName&) const = default;
};

// A predicate or function applied to terms: (at ?r ?p), (distance p1 p2).
// A term is a variable ("?r") or an object or constant name ("p1").
struct Atom {
  std::string name;
  std::vector<std::string> args;
  bool operator==(const Atom&) const = default;
};

// "(name arg1 arg2)": how PDDL writes an atom, a fluent or an action
// instance, and the key ground facts and actions are known by.
std::string call_text(const std::string& name, const std::vector<std::string>& args);

enum class ExprKind { Number, Fluent, Duration, TotalTime, Add, Sub, Mul, Div, Neg };

// A numeric expression: a number, a fluent such as (distance ?a ?b),
// ?duration, total-time, or an arithmetic operation on operands.
struct Expression {
  ExprKind kind = ExprKind::Number;
  double value = 0.0;
  Atom fluent;
  std::vector<Expression> operands;
  bool operator==(const Expression&) const = default;
};

enum class Comparator { Less, LessEqual, Equal, GreaterEqual, Greater };

enum class ConditionKind { And, Atom, Not, Equality, Compare, Or, Imply, Exists, Forall };

// A goal description: atoms, equality of terms and numeric comparisons,
// combined by and, or, not, imply and quantifiers over typed variables.
// `Not` wraps one child, `Imply` two (if, then), a quantifier one (its body).
struct Condition {
  ConditionKind kind = ConditionKind::And;
  Atom atom;                                  // Atom; Equality uses args[0] == args[1]
  Comparator comparator = Comparator::Equal;  // Compare
  std::vector<Expression> sides;              // Compare: left, right
  std::vector<Condition> children;            // And, Or, Not, Imply, Exists, Forall
  std::vector<TypedName> variables;           // Exists, Forall
  bool operator==(const Condition&) const = default;
};

// When a condition or effect of a durative action applies. An instantaneous
// (:action) has only AtStart.
enum class TimeSpec { AtStart, OverAll, AtEnd };

struct TimedCondition {
  TimeSpec when = TimeSpec::AtStart;
  Condition condition;
  bool operator==(const TimedCondition&) const = default;
};

enum class EffectKind { Add, Delete, Assign, Increase, Decrease, ScaleUp, ScaleDown };

// One effect: an atom added or deleted, or a numeric fluent changed by value.
// Under (forall (?x - t) ...) it happens for every object of the type; under
// (when CONDITION ...) only where the condition holds, at the effect's own
// time, in the state before it. The parser gives each effect of a
// (forall ... (when c (and e1 e2))) its own copy of the variables and the
// condition, which means the same.
struct Effect {
  TimeSpec when = TimeSpec::AtStart;
  EffectKind kind = EffectKind::Add;
  Atom atom;  // the atom, or the fluent that changes
  Expression value;
  std::vector<TypedName> variables;   // forall, outermost first
  std::vector<Condition> conditions;  // when, outermost first; all must hold
  bool operator==(const Effect&) const = default;
};

// ?duration >= value (GreaterEqual) or ?duration <= value (LessEqual).
struct DurationBound {
  Comparator comparator = Comparator::GreaterEqual;
  Expression value;
  bool operator==(const DurationBound&) const = default;
};

struct Action {
  std::string name;
  std::vector<TypedName> parameters;
  bool durative = false;
  Expression duration;  // (= ?duration <expression>); durative only
  // (:duration (and (>= ?duration MIN) (<= ?duration MAX))), either or
  // both, instead of `duration`: the plan picks a duration between them.
  std::vector<DurationBound> duration_bounds;
  std::vector<TimedCondition> conditions;
  std::vector<Effect> effects;
  bool operator==(const Action&) const = default;
};

// The same over a list of types with their parents, as while a domain is read.
// Either side may be an (either t1 t2 ...) type: each of `type`'s members
// must descend from one of `ancestor`'s.
bool is_subtype(const std::vector<TypedName>& types, const std::string& type, const std::string& ancestor);

// An (either t1 t2 ...) type, which the parser keeps as that text, is its
// members {"t1", "t2", ...}; any other type is itself.
std::vector<std::string> either_members(const std::string& type);

struct Skeleton {
  std::string name;
  std::vector<TypedName> parameters;
  bool operator==(const Skeleton&) const = default;
};

// (:derived (name ?x - t ...) CONDITION): the atom holds exactly where the
// condition does, in every state; no effect and no initial fact sets it.
// Rules may use each other, and a rule's negation only where no cycle goes
// through it (stratified, as PDDL 2.2 has it).
struct DerivedPredicate {
  Skeleton head;
  Condition body;
  bool operator==(const DerivedPredicate&) const = default;
};

// The order in which derived predicates are worked out: each one's level is
// above those its rules read negated and no lower than those they read as
// they are. `unstratified` names one that depends on its own negation
// (then the levels mean nothing).
struct Strata {
  std::map<std::string, std::size_t, std::less<>> level;
  std::string unstratified;
};
Strata stratify(const std::vector<DerivedPredicate>& rules);

struct Domain {
  std::string name;
  std::vector<std::string> requirements;
  std::vector<TypedName> types;  // each type with its parent
  std::vector<TypedName> constants;
  std::vector<Skeleton> predicates;
  std::vector<Skeleton> functions;
  std::vector<DerivedPredicate> derived;
  std::vector<Action> actions;
  bool operator==(const Domain&) const = default;

  [[nodiscard]] bool is_derived(const std::string& predicate) const;

  [[nodiscard]] const Action* find_action(const std::string& action_name) const;
  // True when `type` is `ancestor` or descends from it.
  [[nodiscard]] bool is_subtype(const std::string& type, const std::string& ancestor) const {
    return pddl::is_subtype(types, type, ancestor);
  }
};

struct FluentValue {
  Atom fluent;
  double value = 0.0;
  bool operator==(const FluentValue&) const = default;
};

// (at 989 (window-open p6)): an atom that becomes true (or false) at a time.
struct TimedLiteral {
  double time = 0.0;
  Atom atom;
  bool positive = true;
  bool operator==(const TimedLiteral&) const = default;
};

struct Metric {
  bool minimize = true;
  Expression expression;
  bool operator==(const Metric&) const = default;
};

struct Problem {
  std::string name;
  std::string domain_name;
  std::vector<std::string> requirements;
  std::vector<TypedName> objects;
  std::vector<Atom> init;
  std::vector<FluentValue> init_values;
  std::vector<TimedLiteral> timed_literals;
  Condition goal;
  std::optional<Metric> metric;
  bool operator==(const Problem&) const = default;
};

}  // namespace mba::pddl
