#include "planner/numeric_direction.hpp"

namespace mba::planner {
namespace {

// How a fluent occurs in an expression, as bits: rising with it, falling
// with it. Both where the expression does not tell (a product of fluents).
constexpr int kRises = 1;
constexpr int kFalls = 2;
constexpr int kEither = kRises | kFalls;

int flip(int s) { return ((s & kRises) != 0 ? kFalls : 0) | ((s & kFalls) != 0 ? kRises : 0); }

int by_sign(double c, int s) { return c > 0 ? s : c < 0 ? flip(s) : 0; }

int occurs(const pddl::GroundExpression& e, int fluent) {
  using pddl::ExprKind;
  switch (e.kind) {
    case ExprKind::Number:
    case ExprKind::Duration:
    case ExprKind::TotalTime: return 0;
    case ExprKind::Fluent: return e.fluent == fluent ? kRises : 0;
    case ExprKind::Add: return occurs(e.operands[0], fluent) | occurs(e.operands[1], fluent);
    case ExprKind::Sub: return occurs(e.operands[0], fluent) | flip(occurs(e.operands[1], fluent));
    case ExprKind::Neg: return flip(occurs(e.operands[0], fluent));
    case ExprKind::Mul:
      if (e.operands[0].is_constant()) return by_sign(e.operands[0].value, occurs(e.operands[1], fluent));
      if (e.operands[1].is_constant()) return by_sign(e.operands[1].value, occurs(e.operands[0], fluent));
      break;
    case ExprKind::Div:
      if (e.operands[1].is_constant()) return by_sign(e.operands[1].value, occurs(e.operands[0], fluent));
      break;
  }
  int any = 0;
  for (const auto& o : e.operands) any |= occurs(o, fluent);
  return any != 0 ? kEither : 0;
}

// Which way the effect moves its fluent.
int moves(const pddl::NumericEffect& effect) {
  const auto& v = effect.value;
  switch (effect.kind) {
    case pddl::EffectKind::Increase: return v.is_constant() ? by_sign(v.value, kRises) : kEither;
    case pddl::EffectKind::Decrease: return v.is_constant() ? by_sign(v.value, kFalls) : kEither;
    default: return kEither;  // assign, scale-up, scale-down
  }
}

}  // namespace

bool may_make_true(const pddl::NumericEffect& effect, const pddl::NumericCondition& condition) {
  // How (left - right) goes with the fluent, and which way it must go.
  const int difference = occurs(condition.left, effect.fluent) | flip(occurs(condition.right, effect.fluent));
  if (difference == 0) return false;
  using pddl::Comparator;
  const bool greater = condition.comparator == Comparator::Greater || condition.comparator == Comparator::GreaterEqual;
  const bool less = condition.comparator == Comparator::Less || condition.comparator == Comparator::LessEqual;
  int needed = kEither;  // equality, or its negation: either way may do
  if (greater || less) needed = (greater != condition.negated) ? kRises : kFalls;
  const int move = moves(effect);
  // The difference rises where the fluent rises and the difference rises
  // with it, or the fluent falls and the difference falls with it.
  int difference_moves = 0;
  if ((move & kRises) != 0) difference_moves |= difference;
  if ((move & kFalls) != 0) difference_moves |= flip(difference);
  return (difference_moves & needed) != 0;
}

}  // namespace mba::planner
