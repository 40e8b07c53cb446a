#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "pddl/ground_task.hpp"
#include "pddl/parser.hpp"
#include "pddl/validator.hpp"
#include "robot_fixture.hpp"

namespace mba::pddl {
namespace {

using ::testing::HasSubstr;

class Validator : public ::testing::Test {
 protected:
  ValidationResult check(const std::string& plan_text, ValidationOptions options = {}) {
    return validate(task_, parse_plan(plan_text, "plan.txt"), options);
  }

  Domain domain_ = testing::robot_domain();
  Problem problem_ = testing::small_problem(domain_);
  GroundTask task_ = ground(domain_, problem_);
};

// Every happening of this plan follows from the last by more than the
// tolerance: goto p2 (10 s), get (2 s), goto p3 (20 s), give (2 s), back to
// p1 (30 s), then wait for the window at 100 and guard 50 s.
const char* kGoodPlan =
    "0.000: (goto r p1 p2) [10.000]\n"
    "10.020: (get-message r m1 p2) [2.000]\n"
    "12.040: (goto r p2 p3) [20.000]\n"
    "32.060: (give-message r m1 p3) [2.000]\n"
    "34.080: (goto r p3 p1) [30.000]\n"
    "100.020: (guard r g1 p1) [50.000]\n";

TEST_F(Validator, AcceptsAGoodPlanAndReportsMakespanAndMetric) {
  const auto r = check(kGoodPlan);
  ASSERT_TRUE(r.valid) << r.describe();
  EXPECT_DOUBLE_EQ(r.makespan, 150.02);
  ASSERT_TRUE(r.metric.has_value());
  EXPECT_NEAR(*r.metric, 150.02 + 0.001 * 60.0, 1e-9);  // travelled 10 + 20 + 30 m
  EXPECT_EQ(r.describe(), "valid: makespan 150.020000, metric 150.080000");
}

TEST_F(Validator, RejectsAStartWhoseConditionIsFalse) {
  const auto r = check("0.000: (goto r p2 p3) [20.000]\n");
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.violation->plan_line, 1);
  EXPECT_THAT(r.violation->message, HasSubstr("condition (at r p2) is false"));
}

TEST_F(Validator, RejectsADurationThatTheDomainDoesNotGive) {
  const auto r = check("0.000: (goto r p1 p2) [12.000]\n");
  ASSERT_FALSE(r.valid);
  EXPECT_THAT(r.violation->message, HasSubstr("its duration is 10.000000, but the plan gives 12.000000"));
  // Within the tolerance, a rounded duration is accepted.
  const auto rounded = check("0.000: (goto r p1 p2) [10.004]\n");
  ASSERT_FALSE(rounded.valid);  // the goal is not met, but the duration is fine
  EXPECT_EQ(rounded.violation->plan_line, 0);
  EXPECT_THAT(rounded.violation->message, HasSubstr("the goal is not met"));
  // A planner that separates happenings by 1 ms still rounds its durations.
  const auto tight = check("0.000: (goto r p1 p2) [10.004]\n", ValidationOptions{.tolerance = 0.001});
  EXPECT_EQ(tight.violation->plan_line, 0) << tight.describe();
}

TEST_F(Validator, RejectsAGuardBeforeItsWindowOpens) {
  const auto r = check("0.000: (guard r g1 p1) [50.000]\n");
  ASSERT_FALSE(r.valid);
  EXPECT_THAT(r.violation->message, HasSubstr("condition (guard-open g1) is false"));
}

TEST_F(Validator, RejectsAGuardThatTheWindowClosesOn) {
  // Starts at 160 inside the window, but the window closes at 200, before its end at 210.
  const auto r = check("160.000: (guard r g1 p1) [50.000]\n");
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.violation->plan_line, 1);
  EXPECT_THAT(r.violation->message, HasSubstr("invariant (guard-open g1) is false at 200.000000"));
  // Ending exactly as the window closes is fine: the invariant covers the open interval.
  const auto on_the_edge = check("150.000: (guard r g1 p1) [50.000]\n");
  EXPECT_EQ(on_the_edge.violation->plan_line, 0);
  EXPECT_THAT(on_the_edge.violation->message, HasSubstr("the goal is not met at the end of the plan: (delivered m1)"));
}

TEST_F(Validator, RejectsInterferingHappeningsWithinTheTolerance) {
  // The get starts exactly when the goto ends and needs the (at r p2) and
  // (idle r) that the end gives: mutually exclusive at one instant.
  const auto r = check("0.000: (goto r p1 p2) [10.000]\n10.000: (get-message r m1 p2) [2.000]\n");
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.violation->plan_line, 2);
  EXPECT_THAT(r.violation->message, HasSubstr("interfere"));
  const auto close = check("0.000: (goto r p1 p2) [10.000]\n10.005: (get-message r m1 p2) [2.000]\n");
  EXPECT_FALSE(close.valid);
  // More than the tolerance apart, the same steps are fine (the goal aside).
  const auto apart = check("0.000: (goto r p1 p2) [10.000]\n10.020: (get-message r m1 p2) [2.000]\n");
  ASSERT_FALSE(apart.valid);
  EXPECT_EQ(apart.violation->plan_line, 0);
  EXPECT_THAT(apart.violation->message, HasSubstr("the goal is not met"));
  // A smaller tolerance accepts the 5 ms separation.
  const auto fine = check("0.000: (goto r p1 p2) [10.000]\n10.005: (get-message r m1 p2) [2.000]\n",
                          ValidationOptions{.tolerance = 0.001});
  EXPECT_EQ(fine.violation->plan_line, 0);
  // Exactly the tolerance apart is apart, as VAL -t 0.001 takes OPTIC's
  // plans; a little less is not.
  const auto epsilon = check("0.000: (goto r p1 p2) [10.000]\n10.001: (get-message r m1 p2) [2.000]\n",
                             ValidationOptions{.tolerance = 0.001});
  EXPECT_EQ(epsilon.violation->plan_line, 0) << epsilon.describe();
  const auto under = check("0.000: (goto r p1 p2) [10.000]\n10.0009: (get-message r m1 p2) [2.000]\n",
                           ValidationOptions{.tolerance = 0.001});
  EXPECT_EQ(under.violation->plan_line, 2) << under.describe();
  EXPECT_THAT(under.violation->message, HasSubstr("closer than the tolerance 0.001 s"));
}

TEST_F(Validator, RejectsAnInvariantBrokenByAnotherAction) {
  // A goto that starts while the get is running takes the robot away from
  // p2, which the get needs over all; the goto's start needs (idle r), so the
  // domain forbids it twice. The start is what VAL reports first.
  const auto r = check(
      "0.000: (goto r p1 p2) [10.000]\n10.020: (get-message r m1 p2) [2.000]\n"
      "11.000: (goto r p2 p3) [20.000]\n");
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.violation->plan_line, 3);
  EXPECT_THAT(r.violation->message, HasSubstr("condition (idle r) is false"));
}

TEST_F(Validator, RejectsUnknownActionsAndMissingDurations) {
  EXPECT_THAT(check("0: (fly r p1 p2) [3]\n").violation->message, HasSubstr("(fly r p1 p2) is not an action"));
  EXPECT_THAT(check("0: (goto r p1 p1) [0.1]\n").violation->message, HasSubstr("static conditions never hold"));
  EXPECT_THAT(check("0: (goto r p1 p2)\n").violation->message, HasSubstr("needs a [duration]"));
}

TEST_F(Validator, AnEmptyPlanIsValidOnlyWhenTheGoalHoldsAtOnce) {
  EXPECT_FALSE(check("").valid);
  Problem trivial = problem_;
  trivial.goal = Condition{.kind = ConditionKind::Atom, .atom = Atom{"idle", {"r"}}};
  const auto r = validate(ground(domain_, trivial), Plan{});
  EXPECT_TRUE(r.valid);
  EXPECT_DOUBLE_EQ(r.makespan, 0.0);
}

const char* kBatteryDomain = R"(
(define (domain battery)
  (:requirements :typing :durative-actions :numeric-fluents)
  (:types place)
  (:predicates (at ?p - place) (charged))
  (:functions (charge) (need ?a ?b - place))
  (:durative-action move
    :parameters (?a ?b - place)
    :duration (= ?duration (need ?a ?b))
    :condition (and (at start (at ?a)) (at start (>= (charge) (need ?a ?b))))
    :effect (and (at start (not (at ?a))) (at end (at ?b)) (at start (decrease (charge) (need ?a ?b)))))
  (:durative-action recharge
    :parameters (?a - place)
    :duration (= ?duration 5)
    :condition (and (over all (at ?a)))
    :effect (and (at end (assign (charge) 10)))))
)";

TEST(ValidatorNumeric, ChecksNumericConditionsAndEffects) {
  const Domain d = parse_domain(kBatteryDomain, "battery.pddl");
  const Problem p = parse_problem(
      "(define (problem b) (:domain battery) (:objects x y - place)"
      " (:init (at x) (= (charge) 6) (= (need x y) 4) (= (need y x) 4)) (:goal (at x))"
      " (:metric minimize (charge)))",
      "b.pddl", d);
  const GroundTask task = ground(d, p);
  // 6 - 4 = 2 is not enough to come back.
  const auto out = validate(task, parse_plan("0: (move x y) [4]\n4.02: (move y x) [4]\n", "p"));
  ASSERT_FALSE(out.valid);
  EXPECT_EQ(out.violation->plan_line, 2);
  EXPECT_THAT(out.violation->message, HasSubstr("numeric condition"));
  // With a recharge between, it is; the metric reads the final charge, 10 - 4.
  const auto ok = validate(task, parse_plan("0: (move x y) [4]\n4.02: (recharge y) [5]\n9.04: (move y x) [4]\n", "p"));
  ASSERT_TRUE(ok.valid) << ok.describe();
  EXPECT_DOUBLE_EQ(*ok.metric, 6.0);
  EXPECT_DOUBLE_EQ(ok.makespan, 13.04);
}

TEST(ValidatorNumeric, ConcurrentIncreasesOfOneFluentDoNotInterfere) {
  const Domain d = parse_domain(R"(
(define (domain counter) (:requirements :durative-actions :numeric-fluents)
  (:predicates (a-done) (b-done))
  (:functions (count))
  (:durative-action a :parameters () :duration (= ?duration 2) :condition ()
    :effect (and (at end (increase (count) 1)) (at end (a-done))))
  (:durative-action b :parameters () :duration (= ?duration 2) :condition ()
    :effect (and (at end (increase (count) 2)) (at end (b-done))))
  (:durative-action reset :parameters () :duration (= ?duration 2) :condition ()
    :effect (at end (assign (count) 0))))
)",
                                "counter.pddl");
  const Problem p = parse_problem(
      "(define (problem c) (:domain counter) (:init (= (count) 0)) (:goal (and (a-done) (b-done) (>= (count) 3))))",
      "c.pddl", d);
  const GroundTask task = ground(d, p);
  EXPECT_TRUE(validate(task, parse_plan("0: (a) [2]\n0: (b) [2]\n", "p")).valid);
  const auto clash = validate(task, parse_plan("0: (a) [2]\n0: (b) [2]\n0: (reset) [2]\n", "p"));
  ASSERT_FALSE(clash.valid);
  EXPECT_THAT(clash.violation->message, HasSubstr("interfere"));
}

// An invariant may become true at the very start of the action that needs
// it, even when the end that makes it true is computed in floating point
// (0.1 + 0.2 is 0.30000000000000004): as driverlog's plans by POPF and
// OPTIC have it, and VAL takes them.
TEST(ValidatorInstants, AnEndAndAStartPrintedAtOneTimeAreOneInstant) {
  const Domain d = parse_domain(R"((define (domain arrive)
      (:requirements :durative-actions)
      (:predicates (there) (done))
      (:durative-action go :parameters () :duration (= ?duration 0.2)
        :condition () :effect (at end (there)))
      (:durative-action work :parameters () :duration (= ?duration 1)
        :condition (over all (there)) :effect (at end (done)))))",
                                "arrive.pddl");
  const Problem p = parse_problem("(define (problem a) (:domain arrive) (:init) (:goal (done)))", "a.pddl", d);
  const GroundTask task = ground(d, p);
  const auto r = validate(task, parse_plan("0.100: (go) [0.200]\n0.300: (work) [1.000]\n", "plan.txt"));
  EXPECT_TRUE(r.valid) << r.describe();
  const auto early = validate(task, parse_plan("0.100: (go) [0.200]\n0.290: (work) [1.000]\n", "early.txt"));
  ASSERT_FALSE(early.valid);
  EXPECT_THAT(early.violation->message, HasSubstr("its invariant (there) is false"));
}

// A flight of duration 0 from a place to itself deletes the place at start
// and adds it at end, in one instant: its own start and end interfere, and
// VAL refuses it ("Mutex violation"). A wait of duration 0 that changes
// nothing is fine.
const char* kSelfFlightDomain = R"((define (domain hop)
    (:requirements :durative-actions :typing)
    (:types place)
    (:predicates (at ?p - place) (waited))
    (:durative-action fly :parameters (?a ?b - place) :duration (= ?duration 0)
      :condition (at start (at ?a)) :effect (and (at start (not (at ?a))) (at end (at ?b))))
    (:durative-action wait :parameters () :duration (= ?duration 0)
      :condition () :effect (at end (waited)))))";

TEST(ValidatorInstants, AStepsOwnStartAndEndInOneInstantMayInterfere) {
  const Domain d = parse_domain(kSelfFlightDomain, "hop.pddl");
  const Problem p = parse_problem(
      "(define (problem h) (:domain hop) (:objects c - place) (:init (at c)) (:goal (and (at c) (waited))))", "h.pddl",
      d);
  const GroundTask task = ground(d, p);
  EXPECT_TRUE(validate(task, parse_plan("0: (wait) [0]\n", "wait.txt")).valid);
  const auto self = validate(task, parse_plan("0: (wait) [0]\n1: (fly c c) [0]\n", "fly.txt"));
  ASSERT_FALSE(self.valid);
  EXPECT_THAT(self.violation->message,
              HasSubstr("the start of (fly c c) (line 2) at 1.000000 and the end of (fly c c)"));
}

}  // namespace
}  // namespace mba::pddl
