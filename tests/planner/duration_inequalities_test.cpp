// Durations given by inequalities: read, written back, checked by the
// validator (any duration between the bounds), and planned for at the
// bounds, with the optimal makespans worked out by hand; an exhausted search
// over bounds alone is not a proof that no plan exists.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "makespan_cases.hpp"
#include "pddl/ground_task.hpp"
#include "pddl/parser.hpp"
#include "pddl/syntax_error.hpp"
#include "pddl/validator.hpp"
#include "pddl/writer.hpp"
#include "planner/builtin_planner.hpp"

namespace mba::planner {
namespace {

// Charging (one at a time) adds 2 per second, for 1 to 10 s; working takes
// 3 s or more; tidying at most 5 s.
const char* kCharger = R"(
(define (domain charger)
  (:requirements :durative-actions :numeric-fluents :duration-inequalities :negative-preconditions)
  (:predicates (charging) (worked) (tidied))
  (:functions (battery))
  (:durative-action charge :parameters ()
    :duration (and (>= ?duration 1) (<= ?duration 10))
    :condition (at start (not (charging)))
    :effect (and (at start (charging)) (at end (not (charging))) (at end (increase (battery) (* 2 ?duration)))))
  (:durative-action work :parameters () :duration (>= ?duration 3)
    :condition (and) :effect (at end (worked)))
  (:durative-action tidy :parameters () :duration (<= ?duration 5)
    :condition (and) :effect (at end (tidied))))
)";

pddl::Problem charger_problem(const pddl::Domain& domain, const std::string& goal) {
  return pddl::parse_problem("(define (problem p) (:domain charger) (:init (= (battery) 0)) (:goal " + goal + "))",
                             "p.pddl", domain);
}

using test::MakespanCase;

class DurationInequalities : public ::testing::TestWithParam<MakespanCase> {};

TEST_P(DurationInequalities, PlansTheOptimalMakespan) {
  const auto domain = pddl::parse_domain(kCharger, "charger.pddl");
  test::expect_makespan(domain, charger_problem(domain, GetParam().goal), GetParam().makespan);
}

INSTANTIATE_TEST_SUITE_P(Charger, DurationInequalities,
                         ::testing::Values(MakespanCase{"(worked)", 3.0},  // the least duration
                                           MakespanCase{"(tidied)", 0.0},  // no lower bound: 0
                                           // 20 needs 10 s of charging: the greatest, in one go
                                           MakespanCase{"(>= (battery) 20)", 10.0},
                                           MakespanCase{"(and (worked) (>= (battery) 2))", 3.0}),
                         [](const auto& param) { return "case" + std::to_string(param.index); });

TEST(DurationInequalities, TheValidatorTakesAnyDurationBetweenTheBounds) {
  const auto domain = pddl::parse_domain(kCharger, "charger.pddl");
  const auto task = pddl::ground(domain, charger_problem(domain, "(>= (battery) 9)"));
  const auto between = pddl::validate(task, pddl::parse_plan("0: (charge) [4.5]", "plan.txt"));
  EXPECT_TRUE(between.valid) << between.describe();
  const auto too_long = pddl::validate(task, pddl::parse_plan("0: (charge) [12]", "plan.txt"));
  ASSERT_FALSE(too_long.valid);
  EXPECT_THAT(too_long.describe(), ::testing::HasSubstr("must be between 1.000000 and 10.000000"));
  const auto too_short = pddl::validate(task, pddl::parse_plan("0: (charge) [3]", "plan.txt"));
  ASSERT_FALSE(too_short.valid);  // 6 is not 9
  EXPECT_THAT(too_short.describe(), ::testing::HasSubstr("(battery)=6"));
}

// Charging once only: 21 cannot be had, but the search tried 1 s and 10 s
// alone, so it says it found no plan, not that none exists.
TEST(DurationInequalities, AnExhaustedSearchOverTheBoundsIsNoProof) {
  const auto domain = pddl::parse_domain(R"(
(define (domain once) (:requirements :durative-actions :numeric-fluents :duration-inequalities :negative-preconditions)
  (:predicates (used)) (:functions (battery))
  (:durative-action charge :parameters () :duration (and (>= ?duration 1) (<= ?duration 10))
    :condition (at start (not (used)))
    :effect (and (at start (used)) (at end (increase (battery) (* 2 ?duration))))))
)",
                                         "once.pddl");
  const auto problem = pddl::parse_problem(
      "(define (problem p) (:domain once) (:init (= (battery) 0)) (:goal (>= (battery) 21)))", "p.pddl", domain);
  const auto r = test::plan_on_a_budget(domain, problem);
  EXPECT_FALSE(r.has_plan());
  EXPECT_EQ(r.status, PlanStatus::NoPlanInTime) << r.message;
  EXPECT_THAT(r.message, ::testing::HasSubstr("at their bounds only"));
}

TEST(DurationInequalities, RoundTripThroughTheWriter) {
  const auto domain = pddl::parse_domain(kCharger, "charger.pddl");
  ASSERT_EQ(domain.actions.at(0).duration_bounds.size(), 2u);
  EXPECT_EQ(pddl::parse_domain(pddl::write_domain(domain), "again.pddl"), domain);
}

struct BadDuration {
  const char* duration;
  const char* message;
};

void PrintTo(const BadDuration& b, std::ostream* os) { *os << b.duration; }

class BadDurations : public ::testing::TestWithParam<BadDuration> {};

TEST_P(BadDurations, AreRefusedWithWhatWasExpected) {
  const std::string text = std::string("(define (domain d) (:durative-action a :parameters ()\n  :duration ") +
                           GetParam().duration + "\n  :condition (and) :effect (and)))";
  try {
    (void)pddl::parse_domain(text, "d.pddl");
    FAIL() << "accepted";
  } catch (const pddl::SyntaxError& e) {
    EXPECT_EQ(e.line(), 2) << e.what();
    EXPECT_THAT(e.what(), ::testing::HasSubstr(GetParam().message));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Parser, BadDurations,
    ::testing::Values(BadDuration{"(and (>= ?duration 1) (>= ?duration 2))", "a second >= bound"},
                      BadDuration{"(at end (<= ?duration 3))", "at start or at end are not supported"},
                      BadDuration{"(and (= ?duration 2) (<= ?duration 3))", "an equality stands alone"},
                      BadDuration{"(< ?duration 3)", "expected (= ?duration EXPRESSION), or (>= ?duration MIN)"},
                      BadDuration{"(and)", "expected (= ?duration EXPRESSION)"}),
    [](const auto& param) { return "case" + std::to_string(param.index); });

}  // namespace
}  // namespace mba::planner
