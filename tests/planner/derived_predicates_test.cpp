// Derived predicates (:derived): read, written back, worked out in every
// state (recursively, and over negation where the rules are stratified),
// checked by the validator and planned for, with the optimal makespans worked
// out by hand.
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

// Rooms in a row, r1 - r2 - r3 - r4, each door opened in 2 s (doors may be
// opened at once); a room is reachable from r1 through open doors, which is
// a recursive rule; visiting (1 s) needs the room reachable.
const char* kRooms = R"(
(define (domain rooms)
  (:requirements :typing :durative-actions :derived-predicates :negative-preconditions :existential-preconditions)
  (:types room)
  (:predicates (door ?a ?b - room) (open ?a ?b - room) (entrance ?r - room)
               (reachable ?r - room) (isolated ?r - room) (visited ?r - room))
  (:derived (reachable ?r - room)
    (or (entrance ?r) (exists (?s - room) (and (reachable ?s) (open ?s ?r)))))
  (:derived (isolated ?r - room) (not (reachable ?r)))
  (:durative-action open-door :parameters (?a ?b - room) :duration (= ?duration 2)
    :condition (at start (door ?a ?b)) :effect (at end (open ?a ?b)))
  (:durative-action visit :parameters (?r - room) :duration (= ?duration 1)
    :condition (at start (reachable ?r)) :effect (at end (visited ?r))))
)";

pddl::Problem rooms_problem(const pddl::Domain& domain, const std::string& goal) {
  return pddl::parse_problem(R"((define (problem p) (:domain rooms) (:objects r1 r2 r3 r4 - room)
  (:init (entrance r1) (door r1 r2) (door r2 r3) (door r3 r4))
  (:goal )" + goal + "))",
                             "p.pddl", domain);
}

using test::MakespanCase;

class DerivedPredicates : public ::testing::TestWithParam<MakespanCase> {};

// A start that reads what an end has just changed (through a rule, too)
// comes one separation (0.02 s) after it.
TEST_P(DerivedPredicates, PlansTheOptimalMakespan) {
  const auto domain = pddl::parse_domain(kRooms, "rooms.pddl");
  test::expect_makespan(domain, rooms_problem(domain, GetParam().goal), GetParam().makespan);
}

INSTANTIATE_TEST_SUITE_P(Rooms, DerivedPredicates,
                         ::testing::Values(MakespanCase{"(visited r1)",
                                                        1.0},  // the entrance: at once
                                                               // three doors at once (2), then the visit (1)
                                           MakespanCase{"(visited r4)", 3.02},
                                           // r3 must stay unreachable (a negated derived atom of a
                                           // higher stratum): only the first door
                                           MakespanCase{"(and (visited r2) (isolated r3))", 3.02},
                                           // a goal on the derived atom itself
                                           MakespanCase{"(reachable r3)", 2.0}),
                         [](const auto& param) { return "case" + std::to_string(param.index); });

TEST(DerivedPredicates, AreWorkedOutInTheInitialStateAndAfterEveryHappening) {
  const auto domain = pddl::parse_domain(kRooms, "rooms.pddl");
  const auto task = pddl::ground(domain, rooms_problem(domain, "(visited r3)"));
  const auto atom = [&](const char* name) {
    const auto it = std::ranges::find(task.atom_names, name);
    EXPECT_NE(it, task.atom_names.end()) << name;
    return task.initial.atoms[static_cast<std::size_t>(it - task.atom_names.begin())];
  };
  EXPECT_TRUE(atom("(reachable r1)"));
  EXPECT_FALSE(atom("(reachable r2)"));
  EXPECT_TRUE(atom("(isolated r2)"));
  // r3 is two doors away: one open door is not enough.
  const auto one_door = pddl::validate(task, pddl::parse_plan(R"(
0.00: (open-door r2 r3) [2.0]
2.02: (visit r3) [1.0])",
                                                              "plan.txt"));
  ASSERT_FALSE(one_door.valid);
  EXPECT_THAT(one_door.describe(), ::testing::HasSubstr("(reachable r3)"));
  const auto both = pddl::validate(task, pddl::parse_plan(R"(
0.00: (open-door r1 r2) [2.0]
0.00: (open-door r2 r3) [2.0]
2.02: (visit r3) [1.0])",
                                                          "plan.txt"));
  EXPECT_TRUE(both.valid) << both.describe();
  // The visit reads what the doors' ends change: at the same instant, they interfere.
  const auto at_once = pddl::validate(task, pddl::parse_plan(R"(
0.00: (open-door r1 r2) [2.0]
0.00: (open-door r2 r3) [2.0]
2.00: (visit r3) [1.0])",
                                                             "plan.txt"));
  EXPECT_FALSE(at_once.valid);
}

TEST(DerivedPredicates, RoundTripThroughTheWriter) {
  const auto domain = pddl::parse_domain(kRooms, "rooms.pddl");
  ASSERT_EQ(domain.derived.size(), 2u);
  EXPECT_EQ(pddl::parse_domain(pddl::write_domain(domain), "again.pddl"), domain);
}

struct BadDomain {
  const char* text;
  int line;
  const char* message;
};

void PrintTo(const BadDomain& b, std::ostream* os) { *os << b.message; }

class DerivedPredicateErrors : public ::testing::TestWithParam<BadDomain> {};

TEST_P(DerivedPredicateErrors, NameTheLineAndWhatIsWrong) {
  try {
    (void)pddl::parse_domain(GetParam().text, "bad.pddl");
    FAIL() << "accepted";
  } catch (const pddl::SyntaxError& e) {
    EXPECT_EQ(e.line(), GetParam().line) << e.what();
    EXPECT_THAT(e.what(), ::testing::HasSubstr(GetParam().message));
  }
}

INSTANTIATE_TEST_SUITE_P(Parser, DerivedPredicateErrors,
                         ::testing::Values(BadDomain{"(define (domain d) (:predicates (p) (q))\n"
                                                     "  (:derived (p) (not (q)))\n"
                                                     "  (:derived (q) (p)))",
                                                     2, "derived predicate 'p' depends on its own negation"},
                                           BadDomain{"(define (domain d) (:predicates (p))\n"
                                                     "  (:derived (r) (p)))",
                                                     2, "derived predicate 'r' is not declared"},
                                           BadDomain{"(define (domain d) (:predicates (p ?x))\n"
                                                     "  (:derived (p) (p)))",
                                                     2, "'p' takes 1 argument(s), found 0"},
                                           BadDomain{"(define (domain d) (:predicates (p) (q))\n"
                                                     "  (:action a :parameters () :effect\n"
                                                     "     (p))\n"
                                                     "  (:derived (p) (q)))",
                                                     3, "'p' is a derived predicate: no effect may change it"},
                                           BadDomain{"(define (domain d) (:predicates (p) (q))\n"
                                                     "  (:derived (p)))",
                                                     2, "expected (:derived (PREDICATE ?x - type ...) CONDITION)"}),
                         [](const auto& param) { return "case" + std::to_string(param.index); });

TEST(DerivedPredicates, AProblemCannotSetOne) {
  const auto domain = pddl::parse_domain(kRooms, "rooms.pddl");
  EXPECT_THAT(
      [&] {
        (void)pddl::parse_problem(
            "(define (problem p) (:domain rooms) (:objects r1 - room)\n"
            "  (:init (reachable r1)) (:goal (visited r1)))",
            "p.pddl", domain);
      },
      ::testing::ThrowsMessage<pddl::SyntaxError>(::testing::HasSubstr("p.pddl:2:10: 'reachable' is a derived")));
}

}  // namespace
}  // namespace mba::planner
