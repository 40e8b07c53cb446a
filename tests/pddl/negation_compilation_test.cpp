#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "pddl/ground_task.hpp"
#include "pddl/negation_compilation.hpp"
#include "pddl/parser.hpp"
#include "pddl/validator.hpp"
#include "pddl/writer.hpp"
#include "robot_fixture.hpp"

namespace mba::pddl {
namespace {

bool has_negated_atom(const Condition& c) {
  if (c.kind == ConditionKind::Not && c.children.front().kind == ConditionKind::Atom) return true;
  return std::ranges::any_of(c.children, has_negated_atom);
}

bool negates_anything(const Domain& d, const Problem& p) {
  for (const Action& a : d.actions)
    for (const TimedCondition& c : a.conditions)
      if (has_negated_atom(c.condition)) return true;
  return has_negated_atom(p.goal);
}

// The robot domain's Guard needs (not (guarded ?g)).
TEST(NegationCompilation, TheRobotDomainLosesItsNegativeConditionsAndKeepsItsPlans) {
  const Domain domain = testing::robot_domain();
  const Problem problem = testing::small_problem(domain);
  ASSERT_TRUE(negates_anything(domain, problem));
  const DomainAndProblem positive = compile_negative_conditions(domain, problem);
  EXPECT_FALSE(negates_anything(positive.domain, positive.problem));
  EXPECT_EQ(std::ranges::count(positive.domain.requirements, std::string{":negative-preconditions"}), 0);
  // (not-guarded g1) holds at first: g1 is not guarded yet.
  EXPECT_NE(std::ranges::find(positive.problem.init, Atom{"not-guarded", {"g1"}}), positive.problem.init.end());
  // It reads back, and the same plan is valid for both, with the same makespan.
  const Domain again = parse_domain(write_domain(positive.domain), "positive-domain.pddl");
  const Problem again_problem = parse_problem(write_problem(positive.problem), "positive-problem.pddl", again);
  const char* plan_text =
      "0.000: (goto r p1 p2) [10.000]\n10.020: (get-message r m1 p2) [2.000]\n12.040: (goto r p2 p3) [20.000]\n"
      "32.060: (give-message r m1 p3) [2.000]\n34.080: (goto r p3 p1) [30.000]\n100.020: (guard r g1 p1) [50.000]\n";
  const Plan plan = parse_plan(plan_text, "plan.txt");
  const ValidationResult original = validate(ground(domain, problem), plan);
  const ValidationResult compiled = validate(ground(again, again_problem), plan);
  ASSERT_TRUE(original.valid) << original.describe();
  ASSERT_TRUE(compiled.valid) << compiled.describe();
  EXPECT_DOUBLE_EQ(original.makespan, compiled.makespan);
  // Guarding twice is refused by both.
  const Plan twice = parse_plan(std::string{plan_text} + "150.040: (guard r g1 p1) [50.000]\n", "twice.txt");
  EXPECT_FALSE(validate(ground(domain, problem), twice).valid);
  EXPECT_FALSE(validate(ground(again, again_problem), twice).valid);
}

// Every effect and timed literal on P does the opposite to not-P; the
// complement's name does not clash with a predicate the domain has.
TEST(NegationCompilation, EffectsTimedLiteralsAndNamesFollow) {
  const Domain d = parse_domain(R"((define (domain doors)
      (:requirements :typing :negative-preconditions :durative-actions :timed-initial-literals)
      (:types door)
      (:predicates (open ?d - door) (not-open ?d - door) (passed ?d - door))
      (:durative-action pass :parameters (?d - door) :duration (= ?duration 1)
        :condition (and (at start (not (open ?d))) (at start (not (passed ?d))))
        :effect (and (at start (open ?d)) (at end (not (open ?d))) (at end (passed ?d))))))",
                                "doors.pddl");
  const Problem p = parse_problem(R"((define (problem two) (:domain doors) (:objects a b - door)
      (:init (open b) (at 5 (not (open b))))
      (:goal (and (passed a) (passed b) (not (open a))))))",
                                  "two.pddl", d);
  const DomainAndProblem c = compile_negative_conditions(d, p);
  EXPECT_FALSE(negates_anything(c.domain, c.problem));
  // not-open is taken: the complement of open is not-not-open.
  ASSERT_NE(std::ranges::find(c.domain.predicates, std::string{"not-not-open"}, &Skeleton::name),
            c.domain.predicates.end());
  EXPECT_NE(std::ranges::find(c.problem.init, Atom{"not-not-open", {"a"}}), c.problem.init.end());
  EXPECT_EQ(std::ranges::find(c.problem.init, Atom{"not-not-open", {"b"}}), c.problem.init.end());
  EXPECT_NE(std::ranges::find(c.problem.init, Atom{"not-passed", {"b"}}), c.problem.init.end());
  ASSERT_EQ(c.problem.timed_literals.size(), 2U);
  EXPECT_EQ(c.problem.timed_literals[1].atom, (Atom{"not-not-open", {"b"}}));
  EXPECT_TRUE(c.problem.timed_literals[1].positive);
  const Action& pass = c.domain.actions.front();
  EXPECT_EQ(pass.effects.size(), 6U);  // each of the three with its opposite
  // a at once; b only once its door has closed at 5.
  const Plan plan = parse_plan("0.000: (pass a) [1.000]\n5.010: (pass b) [1.000]\n", "plan.txt");
  const Plan early = parse_plan("0.000: (pass a) [1.000]\n2.000: (pass b) [1.000]\n", "early.txt");
  for (const auto& [domain, problem] : {std::pair{&d, &p}, std::pair{&c.domain, &c.problem}}) {
    const GroundTask task = ground(*domain, *problem);
    EXPECT_TRUE(validate(task, plan).valid) << validate(task, plan).describe();
    EXPECT_FALSE(validate(task, early).valid);
  }
}

}  // namespace
}  // namespace mba::pddl
