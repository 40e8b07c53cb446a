// `or`, `imply`, `exists`, `forall` and negation over any condition: read,
// grounded, checked by the validator and planned for, with the optimal
// makespan of each case worked out by hand.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "makespan_cases.hpp"
#include "pddl/ground_task.hpp"
#include "pddl/parser.hpp"
#include "pddl/validator.hpp"
#include "pddl/writer.hpp"
#include "planner/builtin_planner.hpp"

namespace mba::planner {
namespace {

const char* kLamps = R"(
(define (domain lamps)
  (:requirements :typing :durative-actions :negative-preconditions :disjunctive-preconditions
                 :existential-preconditions :universal-preconditions)
  (:types room)
  (:predicates (lit ?r - room) (open ?r - room) (seen ?r - room) (done))
  (:durative-action light :parameters (?r - room) :duration (= ?duration 2)
    :condition (at start (not (lit ?r))) :effect (at end (lit ?r)))
  (:durative-action unlock :parameters (?r - room) :duration (= ?duration 5)
    :condition (at start (not (open ?r))) :effect (at end (open ?r)))
  (:durative-action look :parameters (?r - room) :duration (= ?duration 1)
    :condition (and (at start (not (seen ?r))) (at start (or (lit ?r) (open ?r)))) :effect (at end (seen ?r)))
  (:durative-action finish :parameters () :duration (= ?duration 1)
    :condition (at start (forall (?r - room) (lit ?r))) :effect (at end (done))))
)";

pddl::Problem lamps_problem(const pddl::Domain& domain, const std::string& goal) {
  return pddl::parse_problem(
      "(define (problem p) (:domain lamps) (:objects r1 r2 r3 - room) (:init (open r2)) (:goal " + goal + "))",
      "p.pddl", domain);
}

using test::MakespanCase;

class QuantifiedConditions : public ::testing::TestWithParam<MakespanCase> {};

// Lighting takes 2 s and the rooms may be lit at once; looking (1 s) needs
// the room lit or open (r2 is open; unlocking takes 5 s, longer than
// lighting); finishing (1 s) needs every room lit.
// A start that reads what an end has just made true comes one separation
// (0.02 s) after it.
TEST_P(QuantifiedConditions, PlansTheOptimalMakespan) {
  // (The complete phase does not prove these optima within the budget:
  // starting actions at every instant makes many states with the same facts.)
  const auto domain = pddl::parse_domain(kLamps, "lamps.pddl");
  test::expect_makespan(domain, lamps_problem(domain, GetParam().goal), GetParam().makespan);
}

INSTANTIATE_TEST_SUITE_P(
    Lamps, QuantifiedConditions,
    ::testing::Values(MakespanCase{"(done)", 3.02},                         // three lights at once, then finish
                      MakespanCase{"(seen r2)", 1.0},                       // r2 is open: look at once
                      MakespanCase{"(seen r1)", 3.02},                      // light r1, then look
                      MakespanCase{"(exists (?r - room) (seen ?r))", 1.0},  // r2 will do
                      MakespanCase{"(and (lit r1) (imply (lit r1) (seen r3)))", 3.02},  // light r1 and r3, look at r3
                      MakespanCase{"(not (forall (?r - room) (not (seen ?r))))", 1.0},  // exists, in other words
                      MakespanCase{"(or (done) (and (seen r1) (seen r3)))", 3.02}),
    [](const auto& param) { return "case" + std::to_string(param.index); });

TEST(QuantifiedConditions, TheValidatorNamesWhatIsUnmet) {
  const auto domain = pddl::parse_domain(kLamps, "lamps.pddl");
  const auto task = pddl::ground(domain, lamps_problem(domain, "(done)"));
  const auto finish_at_once = pddl::validate(task, pddl::parse_plan("0.0: (finish) [1.0]", "plan.txt"));
  ASSERT_FALSE(finish_at_once.valid);
  EXPECT_THAT(finish_at_once.describe(), ::testing::HasSubstr("(lit r1)"));
  const auto look_in_the_dark = pddl::validate(task, pddl::parse_plan("0.0: (look r1) [1.0]", "plan.txt"));
  ASSERT_FALSE(look_in_the_dark.valid);
  EXPECT_THAT(look_in_the_dark.describe(), ::testing::HasSubstr("one of 2 alternatives"));
}

TEST(QuantifiedConditions, RoundTripThroughTheWriter) {
  const auto domain = pddl::parse_domain(kLamps, "lamps.pddl");
  EXPECT_EQ(pddl::parse_domain(pddl::write_domain(domain), "again.pddl"), domain);
  const auto problem =
      lamps_problem(domain, "(not (forall (?r - room) (imply (lit ?r) (exists (?s - room) (seen ?s)))))");
  EXPECT_EQ(pddl::parse_problem(pddl::write_problem(problem), "again.pddl", domain), problem);
}

// A quantifier's variable may reuse an action parameter's name: inside, it
// is the quantifier's.
TEST(QuantifiedConditions, AQuantifiedVariableShadowsAParameter) {
  const auto domain = pddl::parse_domain(R"(
(define (domain shadow) (:requirements :typing)
  (:types room) (:predicates (lit ?r - room) (done ?r - room))
  (:action mark :parameters (?r - room) :precondition (exists (?r - room) (lit ?r)) :effect (done ?r))))",
                                         "shadow.pddl");
  const auto problem = pddl::parse_problem(
      "(define (problem p) (:domain shadow) (:objects a b - room) (:init (lit b)) (:goal (done a)))", "p.pddl", domain);
  const auto task = pddl::ground(domain, problem);
  EXPECT_TRUE(pddl::validate(task, pddl::parse_plan("0.0: (mark a)", "plan.txt")).valid);
}

// A condition that static facts decide still names its atoms, and VAL
// counts them as read: shipping o (which does not include b) at the instant
// making b ends interferes, as for VAL on IPC 2008 openstacks.
TEST(QuantifiedConditions, WhatStaticFactsDecideStillCountsAsReadForInterference) {
  const auto domain = pddl::parse_domain(R"(
(define (domain shop) (:requirements :typing :durative-actions :quantified-preconditions :disjunctive-preconditions)
  (:types product order) (:predicates (includes ?o - order ?p - product) (made ?p - product) (shipped ?o - order))
  (:durative-action make :parameters (?p - product) :duration (= ?duration 2) :condition (and) :effect (at end (made ?p)))
  (:durative-action ship :parameters (?o - order) :duration (= ?duration 1)
    :condition (at start (forall (?p - product) (imply (includes ?o ?p) (made ?p))))
    :effect (at end (shipped ?o))))
)",
                                         "shop.pddl");
  const auto problem = pddl::parse_problem(
      "(define (problem p) (:domain shop) (:objects a b - product o - order) (:init (includes o a)) "
      "(:goal (and (shipped o) (made b))))",
      "p.pddl", domain);
  const auto task = pddl::ground(domain, problem);
  const auto same_instant =
      pddl::validate(task, pddl::parse_plan("0: (make a) [2]\n0.03: (make b) [1.99]\n2.02: (ship o) [1]", "plan.txt"));
  ASSERT_FALSE(same_instant.valid);
  EXPECT_THAT(same_instant.describe(), ::testing::HasSubstr("interfere"));
  test::expect_makespan(domain, problem, 2.0 + 0.02 + 1.0);
}

}  // namespace
}  // namespace mba::planner
