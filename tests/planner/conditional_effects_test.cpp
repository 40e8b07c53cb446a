// `when` and `forall` in effects: read, written back, grounded, checked by
// the validator and planned for, with the optimal makespans worked out by
// hand on a briefcase that carries whatever is in it.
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

// Moving the case (4 s) takes along every item in it; putting an item in or
// taking it out (1 s) needs the case where the item is, throughout.
const char* kBriefcase = R"(
(define (domain briefcase)
  (:requirements :typing :durative-actions :conditional-effects :negative-preconditions)
  (:types place item)
  (:predicates (case-at ?p - place) (at ?i - item ?p - place) (in ?i - item))
  (:functions (carried))
  (:durative-action move :parameters (?from ?to - place) :duration (= ?duration 4)
    :condition (and (at start (case-at ?from)) (at start (not (= ?from ?to))))
    :effect (and (at start (not (case-at ?from))) (at end (case-at ?to))
                 (forall (?i - item) (when (at start (in ?i)) (at start (not (at ?i ?from)))))
                 (forall (?i - item) (when (at end (in ?i)) (and (at end (at ?i ?to)) (at end (increase (carried) 1)))))))
  (:durative-action put-in :parameters (?i - item ?p - place) :duration (= ?duration 1)
    :condition (and (at start (at ?i ?p)) (at start (not (in ?i))) (over all (case-at ?p)))
    :effect (at end (in ?i)))
  (:durative-action take-out :parameters (?i - item ?p - place) :duration (= ?duration 1)
    :condition (and (at start (in ?i)) (over all (case-at ?p)))
    :effect (at end (not (in ?i)))))
)";

pddl::Problem briefcase_problem(const pddl::Domain& domain, const std::string& goal) {
  return pddl::parse_problem(R"((define (problem p) (:domain briefcase)
  (:objects home office - place a b - item)
  (:init (case-at home) (at a home) (at b home) (= (carried) 0))
  (:goal )" + goal + "))",
                             "p.pddl", domain);
}

using test::MakespanCase;

class ConditionalEffects : public ::testing::TestWithParam<MakespanCase> {};

// A start that reads what an end has just changed comes one separation
// (0.02 s) after it.
TEST_P(ConditionalEffects, PlansTheOptimalMakespan) {
  const auto domain = pddl::parse_domain(kBriefcase, "briefcase.pddl");
  test::expect_makespan(domain, briefcase_problem(domain, GetParam().goal), GetParam().makespan);
}

INSTANTIATE_TEST_SUITE_P(Briefcase, ConditionalEffects,
                         ::testing::Values(
                             // both put in at once (1), then the move (4)
                             MakespanCase{"(and (at a office) (at b office))", 5.02},
                             // only a goes in; b, not in the case, stays
                             MakespanCase{"(and (at a office) (at b home))", 5.02},
                             // a goes, is taken out at the office as the case arrives (the
                             // condition over all holds after the start), the case comes back
                             // without it once a is out
                             MakespanCase{"(and (at a office) (case-at home))", 10.04},
                             // the (when ...) also counts: two items arrive with one move
                             MakespanCase{"(>= (carried) 2)", 5.02}),
                         [](const auto& param) { return "case" + std::to_string(param.index); });

TEST(ConditionalEffects, TheValidatorAppliesAnEffectOnlyWhereItsConditionHolds) {
  const auto domain = pddl::parse_domain(kBriefcase, "briefcase.pddl");
  const auto task = pddl::ground(domain, briefcase_problem(domain, "(and (at a office) (at b office))"));
  // b was never put in: the move leaves it at home.
  const auto only_a = pddl::validate(task, pddl::parse_plan(R"(
0.00: (put-in a home) [1.0]
1.02: (move home office) [4.0])",
                                                            "plan.txt"));
  ASSERT_FALSE(only_a.valid);
  EXPECT_THAT(only_a.describe(), ::testing::HasSubstr("(at b office)"));
  const auto both = pddl::validate(task, pddl::parse_plan(R"(
0.00: (put-in a home) [1.0]
0.00: (put-in b home) [1.0]
1.02: (move home office) [4.0])",
                                                          "plan.txt"));
  EXPECT_TRUE(both.valid) << both.describe();
}

TEST(ConditionalEffects, GroundsOneConditionalEffectPerObjectOfTheForall) {
  const auto domain = pddl::parse_domain(kBriefcase, "briefcase.pddl");
  const auto task = pddl::ground(domain, briefcase_problem(domain, "(at a office)"));
  const auto move = task.find_action("move", {"home", "office"});
  ASSERT_TRUE(move);
  const auto& action = task.actions[static_cast<std::size_t>(*move)];
  EXPECT_EQ(action.start_effects.conditional.size(), 2u);       // (not (at a home)), (not (at b home))
  EXPECT_EQ(action.end_effects.conditional.size(), 4u);         // (at i office) and (carried) for a and b
  EXPECT_THAT(action.start_effects.del, ::testing::SizeIs(1));  // (case-at home), unconditional
}

TEST(ConditionalEffects, RoundTripThroughTheWriter) {
  const auto domain = pddl::parse_domain(kBriefcase, "briefcase.pddl");
  EXPECT_EQ(pddl::parse_domain(pddl::write_domain(domain), "again.pddl"), domain);
  const auto instantaneous = pddl::parse_domain(R"(
(define (domain sweep) (:requirements :typing :adl)
  (:types cell) (:predicates (dirty ?c - cell) (wet ?c - cell) (blocked))
  (:action sweep :parameters ()
    :precondition (not (blocked))
    :effect (forall (?c - cell) (when (and (dirty ?c) (not (wet ?c))) (and (not (dirty ?c)) (wet ?c))))))
)",
                                                "sweep.pddl");
  ASSERT_EQ(instantaneous.actions.at(0).effects.size(), 2u);
  // A condition that is itself a conjunction stays one.
  auto nested = instantaneous;
  nested.actions[0].effects[0].conditions = {
      pddl::Condition{.kind = pddl::ConditionKind::And, .children = instantaneous.actions[0].effects[0].conditions}};
  EXPECT_EQ(pddl::parse_domain(pddl::write_domain(nested), "again.pddl"), nested);
  EXPECT_EQ(instantaneous.actions[0].effects[0].conditions.size(), 2u);  // the conjuncts
  EXPECT_EQ(pddl::parse_domain(pddl::write_domain(instantaneous), "again.pddl"), instantaneous);
}

// Every condition of a happening's (when ...) is read in the state before
// it: sweeping wets what was dirty and dry, once.
TEST(ConditionalEffects, AnInstantaneousActionReadsItsConditionsBeforeItsEffects) {
  const auto domain = pddl::parse_domain(R"(
(define (domain sweep) (:requirements :typing :adl)
  (:types cell) (:predicates (dirty ?c - cell) (wet ?c - cell) (clean ?c - cell))
  (:action sweep :parameters ()
    :precondition (and)
    :effect (forall (?c - cell) (and (when (dirty ?c) (and (not (dirty ?c)) (wet ?c)))
                                     (when (wet ?c) (clean ?c))))))
)",
                                         "sweep.pddl");
  const auto problem = pddl::parse_problem(R"((define (problem p) (:domain sweep) (:objects x y - cell)
  (:init (dirty x) (wet y)) (:goal (and (wet x) (clean y) (not (clean x))))))",
                                           "p.pddl", domain);
  const auto task = pddl::ground(domain, problem);
  EXPECT_TRUE(pddl::validate(task, pddl::parse_plan("0: (sweep)", "plan.txt")).valid);
  const auto twice = pddl::validate(task, pddl::parse_plan("0: (sweep)\n1: (sweep)", "plan.txt"));
  ASSERT_FALSE(twice.valid);  // the second sweep cleans x, which was wet
  EXPECT_THAT(twice.describe(), ::testing::HasSubstr("(clean x)"));
}

TEST(ConditionalEffects, AConditionAtAnotherTimeThanItsEffectIsRefusedByName) {
  try {
    (void)pddl::parse_domain(R"(
(define (domain late) (:requirements :durative-actions :conditional-effects)
  (:predicates (p) (q))
  (:durative-action a :parameters () :duration (= ?duration 1) :condition (and)
    :effect (when (at start (p))
                  (at end (q)))))
)",
                             "late.pddl");
    FAIL() << "accepted";
  } catch (const pddl::SyntaxError& e) {
    EXPECT_EQ(e.line(), 5);
    EXPECT_THAT(e.what(), ::testing::HasSubstr("late.pddl:5"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("expected the condition (at end ...)"));
  }
}

}  // namespace
}  // namespace mba::planner
