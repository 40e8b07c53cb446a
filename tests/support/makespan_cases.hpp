#pragma once

// The language tests' shape: a small domain, goals on it, and for each goal
// the optimal makespan worked out by hand. The built-in planner plans each
// on a budget of expansions (the clock plays no part: the same search on
// every machine), and its plan must have that makespan and validate.
#include <gtest/gtest.h>

#include <chrono>
#include <cstddef>
#include <ostream>
#include <stop_token>

#include "pddl/ground_task.hpp"
#include "pddl/model.hpp"
#include "pddl/validator.hpp"
#include "planner/builtin_planner.hpp"

namespace mba::test {

struct MakespanCase {
  const char* goal;
  double makespan;
};

inline void PrintTo(const MakespanCase& c, std::ostream* os) { *os << c.goal; }

inline planner::PlanResult plan_on_a_budget(const pddl::Domain& domain, const pddl::Problem& problem,
                                            std::size_t expansions = 5000) {
  planner::BuiltinPlanner planner;
  planner::PlanRequest request{&domain, &problem, std::chrono::milliseconds{60000}, true};
  request.max_expansions = expansions;
  return planner.plan(request, std::stop_token{});
}

inline void expect_makespan(const pddl::Domain& domain, const pddl::Problem& problem, double makespan) {
  const auto r = plan_on_a_budget(domain, problem);
  ASSERT_TRUE(r.has_plan()) << r.message;
  EXPECT_NEAR(r.makespan, makespan, 1e-6);
  const auto check = pddl::validate(pddl::ground(domain, problem), *r.plan);
  EXPECT_TRUE(check.valid) << check.describe();
}

}  // namespace mba::test
