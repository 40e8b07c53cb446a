#pragma once

#include "pddl/model.hpp"

namespace mba::pddl {

struct DomainAndProblem {
  Domain domain;
  Problem problem;
};

// The same task without negative conditions, for planners that do not read
// them (OPTIC): each predicate P that a condition or the goal negates gets a
// complement, not-P, true exactly when P is false. Initially it holds for
// every tuple of objects that P's types allow and the initial state does not
// have; every effect and timed literal on P does the opposite to not-P at the
// same time; (not (P x)) becomes (not-P x). The actions keep their names and
// parameters, so a plan for the result is a plan for the original. Negated
// equalities stay: every planner reads those.
[[nodiscard]] DomainAndProblem compile_negative_conditions(const Domain& domain, const Problem& problem);

}  // namespace mba::pddl
