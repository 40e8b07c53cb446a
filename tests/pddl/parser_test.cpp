#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "pddl/parser.hpp"
#include "pddl/syntax_error.hpp"
#include "pddl/writer.hpp"
#include "robot_fixture.hpp"

namespace mba::pddl {
namespace {

using ::testing::HasSubstr;

const char* kFeatures = R"(
; every construct of the supported subset
(define (domain Features)
  (:requirements :strips :typing :negative-preconditions :equality :durative-actions
                 :numeric-fluents :fluents :timed-initial-literals)
  (:types truck car - vehicle place)
  (:constants depot - place)
  (:predicates (at ?v - vehicle ?p - place) (open ?p - place) (ready))
  (:functions (fuel ?v - vehicle) (cost ?a ?b - place) - number (speed))
  (:action refuel
    :parameters (?v - vehicle)
    :precondition (and (at ?v depot) (not (ready)) (< (fuel ?v) 10))
    :effect (and (assign (fuel ?v) 10) (ready)))
  (:durative-action drive
    :parameters (?v - truck ?a ?b - place)
    :duration (= ?duration (/ (cost ?a ?b) (speed)))
    :condition (and (at start (at ?v ?a)) (at start (not (= ?a ?b)))
                    (over all (open ?b)) (at end (>= (fuel ?v) 0)))
    :effect (and (at start (not (at ?v ?a))) (at end (at ?v ?b))
                 (at start (decrease (fuel ?v) (* 0.5 (cost ?a ?b))))
                 (at end (increase (fuel ?v) (- ?duration ?duration)))
                 (at end (scale-up (fuel ?v) 1)) (at end (scale-down (fuel ?v) 1)))))
)";

const char* kFeaturesProblem = R"(
(define (problem f1) (:domain features)
  (:objects t - truck home - place)
  (:init (at t home) (= (fuel t) 3) (= (cost home depot) 4) (= (cost depot home) 4) (= (speed) 2)
         (open depot) (at 5.5 (not (open depot))) (at 7 (open depot)))
  (:goal (and (at t depot) (not (ready)) (> (fuel t) -1)))
  (:metric minimize (+ (total-time) (fuel t))))
)";

TEST(PddlParser, ReadsEveryFeatureOfTheSubset) {
  const Domain d = parse_domain(kFeatures, "features.pddl");
  EXPECT_EQ(d.name, "features");
  EXPECT_EQ(d.requirements.size(), 8U);
  ASSERT_EQ(d.types.size(), 4U);  // truck, car, place, and vehicle implied as a parent
  EXPECT_TRUE(d.is_subtype("truck", "vehicle"));
  EXPECT_TRUE(d.is_subtype("car", "object"));
  EXPECT_FALSE(d.is_subtype("place", "vehicle"));
  ASSERT_EQ(d.actions.size(), 2U);
  const Action& refuel = d.actions[0];
  EXPECT_FALSE(refuel.durative);
  EXPECT_EQ(refuel.conditions.size(), 3U);
  EXPECT_EQ(refuel.effects.size(), 2U);
  EXPECT_EQ(refuel.effects[0].kind, EffectKind::Assign);
  const Action& drive = *d.find_action("drive");
  EXPECT_TRUE(drive.durative);
  EXPECT_EQ(drive.duration.kind, ExprKind::Div);
  ASSERT_EQ(drive.conditions.size(), 4U);
  EXPECT_EQ(drive.conditions[1].condition.kind, ConditionKind::Not);
  EXPECT_EQ(drive.conditions[1].condition.children[0].kind, ConditionKind::Equality);
  EXPECT_EQ(drive.conditions[2].when, TimeSpec::OverAll);
  EXPECT_EQ(drive.conditions[3].when, TimeSpec::AtEnd);
  EXPECT_EQ(drive.conditions[3].condition.kind, ConditionKind::Compare);
  ASSERT_EQ(drive.effects.size(), 6U);
  EXPECT_EQ(drive.effects[2].kind, EffectKind::Decrease);
  EXPECT_EQ(drive.effects[3].value.operands[0].kind, ExprKind::Duration);

  const Problem p = parse_problem(kFeaturesProblem, "f1.pddl", d);
  EXPECT_EQ(p.objects.size(), 2U);
  EXPECT_EQ(p.init.size(), 2U);
  EXPECT_EQ(p.init_values.size(), 4U);
  ASSERT_EQ(p.timed_literals.size(), 2U);
  EXPECT_DOUBLE_EQ(p.timed_literals[0].time, 5.5);
  EXPECT_FALSE(p.timed_literals[0].positive);
  ASSERT_TRUE(p.metric.has_value());
  EXPECT_TRUE(p.metric->minimize);
  EXPECT_EQ(p.metric->expression.operands[0].kind, ExprKind::TotalTime);
}

TEST(PddlParser, RoundTripsThroughTheWriter) {
  for (const char* text : {kFeatures}) {
    const Domain d = parse_domain(text, "a.pddl");
    const Domain again = parse_domain(write_domain(d), "b.pddl");
    EXPECT_EQ(again, d) << write_domain(d);
    const Problem p = parse_problem(kFeaturesProblem, "f1.pddl", d);
    EXPECT_EQ(parse_problem(write_problem(p), "f2.pddl", again), p) << write_problem(p);
  }
  const Domain robot = testing::robot_domain();
  EXPECT_EQ(parse_domain(write_domain(robot), "robot.pddl"), robot);
  const Problem small = testing::small_problem(robot);
  EXPECT_EQ(parse_problem(write_problem(small), "small.pddl", robot), small);
}

// Zenotravel's (at ?x - (either person aircraft) ?c - city).
constexpr const char* kEither = R"((define (domain zeno)
  (:requirements :typing)
  (:types person aircraft city)
  (:predicates (at ?x - (either person aircraft) ?c - city) (in ?p - person ?a - aircraft))
  (:action board :parameters (?p - person ?a - aircraft ?c - city)
    :precondition (and (at ?p ?c) (at ?a ?c)) :effect (and (not (at ?p ?c)) (in ?p ?a)))))";

TEST(PddlParser, EitherTypesTakeAnyOfTheirMembers) {
  const Domain d = parse_domain(kEither, "zeno.pddl");
  EXPECT_EQ(d.predicates[0].parameters[0].type, "(either person aircraft)");
  EXPECT_TRUE(d.is_subtype("person", "(either person aircraft)"));
  EXPECT_TRUE(d.is_subtype("aircraft", "(either person aircraft)"));
  EXPECT_FALSE(d.is_subtype("city", "(either person aircraft)"));
  EXPECT_TRUE(d.is_subtype("(either person aircraft)", "(either aircraft person)"));
  EXPECT_FALSE(d.is_subtype("(either person city)", "(either person aircraft)"));
  EXPECT_TRUE(d.is_subtype("(either person aircraft)", "object"));
  EXPECT_EQ(parse_domain(write_domain(d), "again.pddl"), d) << write_domain(d);

  const std::string objects = "(:objects ann - person plane - aircraft paris rome - city)";
  const Problem p = parse_problem("(define (problem z1) (:domain zeno) " + objects +
                                      " (:init (at ann paris) (at plane paris)) (:goal (in ann plane)))",
                                  "z1.pddl", d);
  EXPECT_EQ(p.init.size(), 2U);
  try {
    (void)parse_problem("(define (problem z2) (:domain zeno) " + objects + " (:init (at rome paris)) (:goal (and)))",
                        "z2.pddl", d);
    FAIL() << "a city taken for a person or an aircraft";
  } catch (const SyntaxError& e) {
    EXPECT_THAT(e.what(), HasSubstr("z2.pddl:1:"));
    EXPECT_THAT(e.what(), HasSubstr("(either person aircraft)"));
  }
}

// PDDL 2.1's f-head may be a bare function symbol: (increase total-fuel-used 3).
TEST(PddlParser, AFunctionWithoutParametersNeedsNoParentheses) {
  const Domain d = parse_domain(R"((define (domain fuel) (:requirements :fluents)
      (:functions (used) (burn ?x))
      (:action fly :parameters (?x) :precondition (< used 10)
        :effect (and (increase used (burn ?x))))))",
                                "fuel.pddl");
  const Domain with_parentheses = parse_domain(R"((define (domain fuel) (:requirements :fluents)
      (:functions (used) (burn ?x))
      (:action fly :parameters (?x) :precondition (< (used) 10)
        :effect (and (increase (used) (burn ?x))))))",
                                               "fuel2.pddl");
  EXPECT_EQ(d, with_parentheses);
  // A function with parameters still needs them.
  EXPECT_THROW((void)parse_domain(R"((define (domain fuel) (:requirements :fluents) (:functions (burn ?x))
      (:action fly :parameters (?x) :precondition (< burn 10) :effect (and))))",
                                  "fuel3.pddl"),
               SyntaxError);
}

// IPC 2002's rovers declares :duration-inequalities and gives every
// duration with (= ?duration ...): such a domain is read, with fixed
// durations (the inequalities themselves: duration_inequalities_test).
TEST(PddlParser, TheDurationInequalitiesFlagAloneIsRead) {
  const Domain d = parse_domain(R"((define (domain r) (:requirements :durative-actions :duration-inequalities)
      (:predicates (p))
      (:durative-action a :parameters () :duration (= ?duration 5) :condition () :effect (at end (p)))))",
                                "r.pddl");
  ASSERT_EQ(d.actions.size(), 1U);
  EXPECT_EQ(d.actions[0].duration.value, 5.0);
  EXPECT_THAT(d.requirements, ::testing::Contains(":duration-inequalities"));
}

// IPC 2006 storage declares area under object, then under surface.
TEST(PddlParser, ATypeDeclaredAgainTakesTheMoreSpecificParent) {
  const Domain d = parse_domain(
      "(define (domain s) (:requirements :typing) (:types hoist area - object "
      "store - area area crate - surface))",
      "s.pddl");
  EXPECT_TRUE(d.is_subtype("store", "surface"));
  EXPECT_EQ(parse_domain(write_domain(d), "again.pddl"), d);
  EXPECT_THROW((void)parse_domain("(define (domain s) (:types a - b a - c))", "s2.pddl"), SyntaxError);
}

// Inside (exists (?r - key) ...), ?r is the key, whatever the action's ?r is.
TEST(PddlParser, AQuantifiedVariableIsTypedAsTheQuantifierSays) {
  const Domain d = parse_domain(R"((define (domain k) (:requirements :typing :existential-preconditions)
      (:types room key) (:predicates (has ?k - key) (done ?r - room))
      (:action a :parameters (?r - room) :precondition (exists (?r - key) (has ?r)) :effect (done ?r))))",
                                "k.pddl");
  EXPECT_EQ(d.actions.size(), 1U);
}

TEST(PddlParser, NumbersReadBackExactly) {
  const Domain robot = testing::robot_domain();
  Problem p = testing::small_problem(robot);
  p.init_values[0].value = 0.1 + 0.2;  // not representable in few digits
  p.timed_literals[0].time = 989.000000001;
  EXPECT_EQ(parse_problem(write_problem(p), "x.pddl", robot), p);
}

// PDDL has no exponents, and VAL's reader (OPTIC's, POPF's) refuses them.
TEST(PddlWriter, NumbersHaveNoExponent) {
  EXPECT_EQ(write_number(0.0001), "0.0001");
  EXPECT_EQ(write_number(1e6), "1000000");
  EXPECT_EQ(write_number(-2.5e-7), "-0.00000025");
  const Domain robot = testing::robot_domain();
  Problem p = testing::small_problem(robot);
  p.init_values[0].value = 1e-4;
  const std::string text = write_problem(p);
  EXPECT_NE(text.find(" 0.0001)"), std::string::npos) << text;
  EXPECT_EQ(parse_problem(text, "x.pddl", robot), p);
}

// Each malformed text, the line:column the error must name, and what it must say.
struct BadText {
  const char* text;
  const char* where;
  const char* says;
};

// Names the case by what it must say, not by its bytes, so that test names stay the same.
void PrintTo(const BadText& b, std::ostream* os) { *os << '"' << b.says << '"'; }

class PddlDomainErrors : public ::testing::TestWithParam<BadText> {};

TEST_P(PddlDomainErrors, NameTheLineColumnAndWhatWasExpected) {
  try {
    parse_domain(GetParam().text, "bad.pddl");
    FAIL() << "accepted: " << GetParam().text;
  } catch (const SyntaxError& e) {
    EXPECT_THAT(e.what(), HasSubstr(std::string("bad.pddl:") + GetParam().where + ":"));
    EXPECT_THAT(e.what(), HasSubstr(GetParam().says));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Syntax, PddlDomainErrors,
    ::testing::Values(
        BadText{"", "1:1", "empty text"}, BadText{"(define (domain d)", "1:1", "never closed"},
        BadText{"(define (domain d)))", "1:20", "unexpected ')'"},
        BadText{"(define (domain d)) (x)", "1:21", "one (define ...) only"},
        BadText{"(defin (domain d))", "1:1", "expected (define ...)"},
        BadText{"(define (problem d))", "1:9", "expected (domain NAME)"},
        BadText{"(define (domain d) (:requirements :preferences))", "1:35",
                "requirement :preferences is not supported"},
        BadText{"(define (domain d) (:requirements :fancy))", "1:35", "unknown requirement ':fancy'"},
        BadText{"(define (domain d)\n  (:predicates (p ?x - thing)))", "2:24", "type 'thing' is not declared"},
        BadText{"(define (domain d) (:predicates (p)) (:action a :parameters () :precondition (q) :effect (p)))",
                "1:79", "predicate 'q' is not declared"},
        BadText{
            "(define (domain d) (:predicates (p ?x)) (:action a :parameters (?y) :precondition (p ?z) :effect ())) ",
            "1:86", "'?z' is not a parameter"},
        BadText{"(define (domain d) (:predicates (p ?x)) (:action a :parameters (?y) :precondition (p) :effect ()))",
                "1:83", "takes 1 argument(s), found 0"},
        BadText{"(define (domain d) (:predicates (p)) (:action a :parameters () :precondition (imply (p)) "
                ":effect ()))",
                "1:78", "expected (imply CONDITION CONDITION)"},
        BadText{"(define (domain d) (:predicates (p)) (:action a :parameters () :precondition (forall ?x (p)) "
                ":effect ()))",
                "1:78", "expected (forall (?VARIABLE - TYPE ...) CONDITION)"},
        BadText{"(define (domain d) (:predicates (p)) (:action a :parameters () :precondition (exists () (p)) "
                ":effect ()))",
                "1:86", "quantifies over no variable"},
        BadText{"(define (domain d) (:predicates (p ?x)) (:action a :parameters () :precondition (exists (x) (p x)) "
                ":effect ()))",
                "1:89", "expected a variable such as ?x, found 'x'"},
        BadText{"(define (domain d) (:predicates (p ?x)) (:action a :parameters () :precondition (forall (?x) (p ?y)) "
                ":effect ()))",
                "1:97", "'?y' is not a parameter"},
        BadText{"(define (domain d) (:predicates (p)) (:action a :parameters () :effect (when (p))))", "1:72",
                "expected (when CONDITION EFFECT)"},
        BadText{"(define (domain d) (:predicates (p ?x)) (:action a :parameters () :effect (forall (?x) (q ?x))))",
                "1:89", "predicate 'q' is not declared"},
        BadText{"(define (domain d) (:predicates (p ?x)) (:action a :parameters () :effect (forall (?x) (p ?y))))",
                "1:91", "'?y' is not a parameter"},
        BadText{"(define (domain d) (:predicates (p)) (:action a :parameters () :effect (forall () (p))))", "1:80",
                "quantifies over no variable"},
        BadText{"(define (domain d) (:predicates (p)) (:durative-action a :parameters () :duration (= ?duration 1) "
                ":condition () :effect (when (over all (p)) (at end (p)))))",
                "1:127", "expected the condition (at end ...)"},
        BadText{"(define (domain d) (:predicates (p)) (:durative-action a :parameters () :duration (at start (<= "
                "?duration 3)) "
                ":condition () :effect ()))",
                "1:83", "duration constraints at start or at end are not supported"},
        BadText{"(define (domain d) (:predicates (p)) (:durative-action a :parameters () :condition () :effect ()))",
                "1:38", "has no :duration"},
        BadText{"(define (domain d) (:functions (f)) (:durative-action a :parameters () :duration (= ?duration 1) "
                ":condition () :effect (at end (increase (f) (* #t 2)))))",
                "1:142", "continuous effects"},
        BadText{"(define (domain d) (:predicates (p)) (:durative-action a :parameters () :duration (= ?duration 1) "
                ":condition (at begin (p)) :effect ()))",
                "1:110", "expected (at start ...), (over all ...) or (at end ...)"},
        BadText{"(define (domain d) (:functions (f)) (:action a :parameters () :precondition (< (f) x) :effect ()))",
                "1:84", "expected a number or a (function ...), found 'x'"},
        BadText{"(define (domain d) (:functions (f)) (:action a :parameters () :precondition (< (g) 1) :effect ()))",
                "1:81", "function 'g' is not declared"},
        BadText{
            "(define (domain d) (:predicates (p)) (:action a :parameters () :precondition (p) :effect (p) :cost 3))",
            "1:94", "unexpected ':cost'"},
        BadText{"(define (domain d) (:derived (p) (p)))", "1:30", "derived predicate 'p' is not declared"},
        BadText{"(define (domain d) (:types b c a - (either b c)))", "1:20", "a type's parent must be one type"},
        BadText{"(define (domain d) (:types a - b b - c c - a))", "1:20",
                "type 'a' is its own ancestor: its parents go round in a circle"},
        BadText{"(define (domain d) (:types a - a))", "1:20", "type 'a' is its own ancestor"},
        BadText{"(define (domain d) (:types b) (:predicates (p ?x - (either))))", "1:52",
                "expected a type name or (either TYPE ...)"},
        BadText{"(define (domain d) (:types b) (:predicates (p ?x - (either b z))))", "1:62",
                "type 'z' is not declared"},
        BadText{"(define (domain d) (:predicates (p) (p)))", "1:37", "declared twice"},
        BadText{"(define (domain d) (:functions (f) - object))", "1:36", "only numeric functions"},
        BadText{"(define (domain d) (:whatever))", "1:20", "unknown domain section ':whatever'"}));

class PddlProblemErrors : public ::testing::TestWithParam<BadText> {};

TEST_P(PddlProblemErrors, NameTheLineColumnAndWhatWasExpected) {
  const Domain robot = testing::robot_domain();
  try {
    parse_problem(GetParam().text, "bad.pddl", robot);
    FAIL() << "accepted: " << GetParam().text;
  } catch (const SyntaxError& e) {
    EXPECT_THAT(e.what(), HasSubstr(std::string("bad.pddl:") + GetParam().where + ":"));
    EXPECT_THAT(e.what(), HasSubstr(GetParam().says));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Syntax, PddlProblemErrors,
    ::testing::Values(
        BadText{"(define (problem x) (:domain other) (:goal (and)))", "1:30", "the domain is 'mba'"},
        BadText{"(define (problem x) (:goal (and)))", "1:1", "names no (:domain"},
        BadText{"(define (problem x) (:domain mba))", "1:1", "has no (:goal"},
        BadText{"(define (problem x) (:domain mba) (:objects r - robot)\n (:init (at r p9)) (:goal (and)))", "2:15",
                "'p9' is not a declared object"},
        BadText{"(define (problem x) (:domain mba) (:objects r - robot p - waypoint)\n (:init (at p r)) (:goal (and)))",
                "2:13", "'p' is a waypoint, but 'at' wants a robot"},
        BadText{"(define (problem x) (:domain mba) (:objects r - robot)\n (:init (= (speed r) fast)) (:goal (and)))",
                "2:22", "expected a number"},
        BadText{"(define (problem x) (:domain mba) (:objects r - robot)\n (:init (= (speed r) 1) (= (speed r) 2)) "
                "(:goal (and)))",
                "2:25", "given a value twice"},
        BadText{"(define (problem x) (:domain mba) (:objects r - robot)\n (:init (at -5 (idle r))) (:goal (and)))",
                "2:13", "before time 0"},
        BadText{"(define (problem x) (:domain mba) (:objects r - robot) (:init) (:goal (idle ?r)))", "1:77",
                "variable '?r' in a problem"},
        BadText{
            "(define (problem x) (:domain mba) (:objects r - robot) (:init) (:goal (and)) (:metric most (total-time)))",
            "1:87", "expected minimize or maximize"},
        BadText{"(define (problem x) (:domain mba) (:objects r - droid) (:init) (:goal (and)))", "1:49",
                "type 'droid' is not declared"},
        BadText{"(define (problem x) (:domain mba) (:objects r r - robot) (:init) (:goal (and)))", "1:35",
                "declared twice"}));

TEST(PddlParser, AFileThatCannotBeReadIsNamed) {
  try {
    load_domain("/nonexistent/domain.pddl");
    FAIL();
  } catch (const SyntaxError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/domain.pddl: cannot open the file");
  }
}

TEST(PddlParser, NamesAreCaseInsensitive) {
  const Domain d =
      parse_domain("(DEFINE (DOMAIN Up) (:PREDICATES (P ?X)) (:ACTION A :PARAMETERS (?Y) :EFFECT (P ?Y)))", "up.pddl");
  EXPECT_EQ(d.name, "up");
  EXPECT_EQ(d.actions[0].effects[0].atom.args[0], "?y");
}

}  // namespace
}  // namespace mba::pddl
