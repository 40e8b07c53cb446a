#pragma once

#include <chrono>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <stdexcept>
#include <stop_token>
#include <string>
#include <vector>

#include "pddl/model.hpp"

namespace mba::pddl {

inline constexpr double kUndefined = std::numeric_limits<double>::quiet_NaN();

// The facts and numeric values at one moment. An undefined fluent is NaN:
// any condition that reads it is false, any effect that reads it an error.
struct State {
  std::vector<bool> atoms;
  std::vector<double> values;
  bool operator==(const State&) const = default;
};

// A numeric expression over ground fluents (indices into State::values);
// fluents that no effect changes are already folded into numbers.
struct GroundExpression {
  ExprKind kind = ExprKind::Number;
  double value = 0.0;
  int fluent = -1;
  std::vector<GroundExpression> operands;

  [[nodiscard]] double evaluate(std::span<const double> values, double duration = kUndefined,
                                double total_time = kUndefined) const;
  [[nodiscard]] bool is_constant() const { return kind == ExprKind::Number; }
  void collect_fluents(std::vector<int>& out) const;
};

struct Literal {
  int atom = -1;
  bool positive = true;
};

struct NumericCondition {
  Comparator comparator = Comparator::Equal;
  bool negated = false;
  GroundExpression left;
  GroundExpression right;

  [[nodiscard]] bool holds(std::span<const double> values, double duration = kUndefined) const;
};

// A conjunction of literals, numeric comparisons and disjunctions (what
// `or`, `imply` and `exists` ground to; `forall` grounds to a conjunction).
// Static facts are already decided: `never` marks a condition that a static
// fact makes false, and alternatives they decide are gone.
struct GroundCondition {
  std::vector<Literal> literals;
  std::vector<NumericCondition> numeric;
  std::vector<std::vector<GroundCondition>> any_of;  // each: one of its alternatives holds
  // Atoms of alternatives that static facts decided, which the condition
  // no longer tests: VAL still counts them as read when it looks for
  // interfering happenings (openstacks' ship-order and the (made ?p) of a
  // product the order does not include), and so does MBA.
  std::vector<int> mentioned;
  bool never = false;

  [[nodiscard]] bool holds(const State& state, double duration = kUndefined) const;
  // Appends the fluents its numeric comparisons read.
  void collect_fluents(std::vector<int>& out) const;
  // Appends the atoms it reads, alternatives included.
  void collect_atoms(std::vector<int>& out) const;
  // The same, and the atoms it mentions: what interference counts as read.
  void collect_mentioned(std::vector<int>& out) const;
  [[nodiscard]] bool always() const { return !never && literals.empty() && numeric.empty() && any_of.empty(); }
};

struct NumericEffect {
  int fluent = -1;
  EffectKind kind = EffectKind::Assign;
  GroundExpression value;
};

// Effects under a (when ...): they happen where `condition` holds in the
// state before the happening.
struct ConditionalEffect {
  GroundCondition condition;
  std::vector<int> add;
  std::vector<int> del;
  std::vector<NumericEffect> numeric;
};

struct GroundEffects {
  std::vector<int> add;
  std::vector<int> del;
  std::vector<NumericEffect> numeric;
  std::vector<ConditionalEffect> conditional;

  // Applies the effects to `state` as one happening: every condition and
  // value is computed from the state before it, deletions come before
  // additions. Returns false (and changes nothing numeric) when an effect
  // reads an undefined fluent.
  bool apply(State& state, double duration = kUndefined) const;
  // Calls f(atom) for each atom it may add (or delete): the unconditional
  // ones and those of every (when ...), as analyses that must not miss an
  // effect want them.
  template <typename F>
  void for_each_add(F&& f) const {
    for (const int a : add) f(a);
    for (const auto& c : conditional)
      for (const int a : c.add) f(a);
  }
  template <typename F>
  void for_each_delete(F&& f) const {
    for (const int a : del) f(a);
    for (const auto& c : conditional)
      for (const int a : c.del) f(a);
  }
  template <typename F>
  void for_each_numeric(F&& f) const {
    for (const auto& n : numeric) f(n);
    for (const auto& c : conditional)
      for (const auto& n : c.numeric) f(n);
  }
};

struct GroundAction {
  std::string name;
  std::vector<std::string> args;
  bool durative = false;
  GroundExpression duration;
  GroundCondition at_start;
  GroundCondition over_all;
  GroundCondition at_end;
  GroundEffects start_effects;
  GroundEffects end_effects;
  // Where the domain bounds the duration instead of fixing it: the least and
  // the greatest (infinity where none) it may take. `duration` is then the
  // one the search gives this instance: the least, and, where conditions or
  // effects read ?duration, a second instance of the same signature has the
  // greatest.
  std::optional<std::pair<GroundExpression, GroundExpression>> duration_bounds;

  [[nodiscard]] std::string signature() const;  // "(goto r p1 p3)"
  [[nodiscard]] bool has_conditional_effects() const {
    return !start_effects.conditional.empty() || !end_effects.conditional.empty();
  }
};

struct GroundTimedLiteral {
  double time = 0.0;
  int atom = -1;
  bool positive = true;
};

// One binding of a derived predicate's rule: `head` holds where `body` does.
struct DerivedRule {
  int head = -1;
  GroundCondition body;
  std::size_t stratum = 0;
};

struct GroundMetric {
  bool minimize = true;
  GroundExpression expression;
};

// A problem with every action instantiated over the objects: the common
// ground of the validator and the planner, so that both read PDDL the same
// way. Atoms and fluents that never change are folded away.
struct GroundTask {
  std::vector<std::string> atom_names;
  std::vector<std::string> fluent_names;
  State initial;
  std::vector<GroundAction> actions;
  std::vector<GroundTimedLiteral> timed_literals;  // by time
  GroundCondition goal;
  std::optional<GroundMetric> metric;
  // Some durations are chosen from bounds, and the search tries the bounds
  // only: an exhausted search proves nothing then.
  bool durations_at_bounds_only = false;
  std::vector<DerivedRule> derived_rules;  // by stratum
  std::vector<int> derived_atoms;          // the heads of the rules
  // Per derived atom, the other atoms its rules read, through other derived
  // ones: what a condition on it really reads.
  std::map<int, std::vector<int>> derived_reads;

  // Sets the derived atoms of `state` from the others and the values: the
  // least fixpoint of the rules, stratum by stratum. Whatever changes a
  // state calls it after each happening.
  void update_derived(State& state) const;
  // Appends, for each derived atom in `atoms`, what it really reads.
  void expand_derived(std::vector<int>& atoms) const;

  // The action with this name and these arguments, if any instance of it can
  // ever apply.
  [[nodiscard]] std::optional<int> find_action(const std::string& name, const std::vector<std::string>& args) const;
  // The first part of `condition` that is false in `state`, as text; "" if none.
  [[nodiscard]] std::string first_unmet(const GroundCondition& condition, const State& state,
                                        double duration = kUndefined) const;
  // Removes the actions that can never apply: a condition they need at
  // their start is a fact that nothing (initially, an action, a timed
  // literal) can make true, even ignoring deletions. Planners want the
  // smaller task; a validator keeps them, to say which condition fails.
  void remove_unreachable_actions();
  // Per atom, whether only timed literals change it (a Guard's window): such
  // a fact is a function of the clock, not of what the plan did.
  [[nodiscard]] std::vector<char> clock_atoms() const;

  std::map<std::string, int, std::less<>> action_index;  // signature -> action
};

// When grounding must give up: a problem of many objects can have more
// instances than a planner's time allows, and its caller's timeout covers
// the grounding too.
struct GroundLimits {
  std::optional<std::chrono::steady_clock::time_point> deadline;
  std::stop_token stop;
};

// Grounding stopped by its limits; `cancelled` when by the stop token.
class GroundingStopped : public std::runtime_error {
 public:
  explicit GroundingStopped(bool by_stop)
      : std::runtime_error(by_stop ? "grounding cancelled" : "grounding did not finish in time"), cancelled(by_stop) {}
  bool cancelled;
};

// Instantiates `problem` over `domain` (grounder.cpp). Both come from the parser, which has
// already checked names, arities and types. Throws GroundingStopped past `limits`.
GroundTask ground(const Domain& domain, const Problem& problem, const GroundLimits& limits = {});

}  // namespace mba::pddl
