// Numeric conditions in the relaxed planning graph, and the search phases
// that look for any plan (hill climbing, greedy search by actions): a
// plane that must refuel before it can fly. Durations and makespans are
// worked out by hand beside each test.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "pddl/ground_task.hpp"
#include "pddl/parser.hpp"
#include "planner/builtin_planner.hpp"
#include "planner/numeric_direction.hpp"
#include "planner/search_phases.hpp"
#include "planner/temporal_relaxation.hpp"

namespace mba::planner {
namespace {

using namespace std::chrono_literals;

const double kEpsilon = SearchOptions{}.epsilon;

// fly needs 10 fuel and burns it; refuel (4 s) fills the tank to 30.
const std::string kPlaneHead = R"(
(define (domain plane) (:requirements :typing :durative-actions :numeric-fluents)
  (:types city)
  (:predicates (at ?c - city) (road ?a ?b - city))
  (:functions (fuel))
  (:durative-action fly :parameters (?a ?b - city) :duration (= ?duration 5)
    :condition (and (at start (at ?a)) (at start (road ?a ?b)) (at start (>= (fuel) 10)))
    :effect (and (at start (not (at ?a))) (at end (at ?b)) (at start (decrease (fuel) 10)))))";
const std::string kRefuel = R"(
  (:durative-action refuel :parameters (?c - city) :duration (= ?duration 4)
    :condition (and (over all (at ?c)) (at start (< (fuel) 30)))
    :effect (at end (assign (fuel) 30))))";
const std::string kPlaneDomain = kPlaneHead + kRefuel + ")";
// The same plane, no refuelling: the fuel can only fall.
const std::string kNoRefuelDomain = kPlaneHead + ")";

const char* kEmptyTank = R"(
(define (problem p) (:domain plane) (:objects a b - city)
  (:init (at a) (road a b) (= (fuel) 0)) (:goal (at b)))
)";

// The condition of one action `go`, over fluents x and y (both changed by
// it, so that neither is folded into a number), with effects on them.
class Condition {
 public:
  explicit Condition(const std::string& condition)
      : domain_(pddl::parse_domain(
            "(define (domain d) (:requirements :numeric-fluents) (:predicates (done)) (:functions (x) (y)) "
            "(:action go :parameters () :precondition " +
                condition + " :effect (and (done) (increase (x) 1) (increase (y) 1))))",
            "d.pddl")),
        task_(pddl::ground(domain_, pddl::parse_problem("(define (problem p) (:domain d) (:init (= (x) 1) (= (y) "
                                                        "1)) (:goal (done)))",
                                                        "p.pddl", domain_))) {}

  // Whether `kind` by `by` on the fluent named may make the condition true.
  bool helped_by(pddl::EffectKind kind, double by, const std::string& fluent = "(x)") const {
    const auto it = std::ranges::find(task_.fluent_names, fluent);
    EXPECT_NE(it, task_.fluent_names.end()) << fluent;
    const pddl::NumericEffect e{static_cast<int>(it - task_.fluent_names.begin()), kind,
                                pddl::GroundExpression{.kind = pddl::ExprKind::Number, .value = by}};
    return may_make_true(e, task_.actions.at(0).at_start.numeric.at(0));
  }

 private:
  pddl::Domain domain_;
  pddl::GroundTask task_;
};

struct DirectionCase {
  const char* condition;
  pddl::EffectKind kind;
  double by;
  const char* fluent;
  bool helps;
};

TEST(NumericDirection, AnEffectHelpsOnlyTheWayTheConditionNeeds) {
  using enum pddl::EffectKind;
  const DirectionCase cases[] = {
      {"(>= (x) 5)", Increase, 3, "(x)", true},
      {"(>= (x) 5)", Decrease, 3, "(x)", false},
      {"(>= (x) 5)", Increase, -3, "(x)", false},  // a negative increase lowers x
      {"(>= (x) 5)", Decrease, -3, "(x)", true},
      {"(>= (x) 5)", Increase, 0, "(x)", false},
      {"(>= (x) 5)", Assign, 0, "(x)", true},     // an assignment may go either way
      {"(>= (x) 5)", Increase, 3, "(y)", false},  // not read
      {"(< (x) 5)", Decrease, 1, "(x)", true},
      {"(< (x) 5)", Increase, 1, "(x)", false},
      {"(not (>= (x) 5))", Decrease, 1, "(x)", true},
      {"(not (>= (x) 5))", Increase, 1, "(x)", false},
      // Room left: 10 - x >= y. Less x or less y makes room.
      {"(>= (- 10 (x)) (y))", Decrease, 1, "(x)", true},
      {"(>= (- 10 (x)) (y))", Increase, 1, "(x)", false},
      {"(>= (- 10 (x)) (y))", Decrease, 1, "(y)", true},
      {"(>= (- 10 (x)) (y))", Increase, 1, "(y)", false},
      {"(>= (* -2 (x)) 4)", Increase, 1, "(x)", false},
      {"(>= (* -2 (x)) 4)", Decrease, 1, "(x)", true},
      // A product of fluents does not tell: either way may help.
      {"(>= (* (x) (y)) 4)", Decrease, 1, "(x)", true},
      {"(>= (* (x) (y)) 4)", Increase, 1, "(x)", true},
      {"(= (x) 4)", Decrease, 1, "(x)", true},
      {"(= (x) 4)", Increase, 1, "(x)", true},
  };
  for (const auto& c : cases)
    EXPECT_EQ(Condition{c.condition}.helped_by(c.kind, c.by, c.fluent), c.helps)
        << c.condition << " by " << c.by << " on " << c.fluent;
}

// With an empty tank the flight needs a refuel first: the relaxed plan is
// refuel (4 s), then fly (5 s), and the goal is 9 s away at the earliest.
TEST(NumericRelaxation, AConditionOnAFluentNeedsAnEffectThatMovesItItsWay) {
  const auto domain = pddl::parse_domain(kPlaneDomain, "plane.pddl");
  const auto problem = pddl::parse_problem(kEmptyTank, "p.pddl", domain);
  const auto task = pddl::ground(domain, problem);
  TemporalRelaxation relaxation(task);
  const auto e = relaxation.estimate(task.initial, 0.0, {}, 0);
  ASSERT_FALSE(e.dead_end());
  EXPECT_DOUBLE_EQ(e.earliest_goal, 9.0);
  EXPECT_EQ(e.relaxed_actions, 2);
  const auto refuel = task.find_action("refuel", {"a"});
  ASSERT_TRUE(refuel.has_value());
  EXPECT_TRUE(relaxation.in_relaxed_plan(*refuel));  // helpful: the search tries it first
}

// Without a refuel nothing can raise the fuel: the relaxation sees that no
// flight can ever start, in the initial state.
TEST(NumericRelaxation, AConditionNothingCanMakeTrueIsADeadEnd) {
  const auto domain = pddl::parse_domain(kNoRefuelDomain, "plane.pddl");
  const auto problem = pddl::parse_problem(kEmptyTank, "p.pddl", domain);
  const auto task = pddl::ground(domain, problem);
  TemporalRelaxation relaxation(task);
  EXPECT_TRUE(relaxation.estimate(task.initial, 0.0, {}, 0).dead_end());
}

PlanResult solve(const pddl::Domain& d, const pddl::Problem& p, const std::string& phases) {
  SearchOptions options;
  options.phases = parse_search_phases(phases);
  BuiltinPlanner planner(options);
  return planner.plan(PlanRequest{&d, &p, 10000ms, false}, std::stop_token{});
}

// Refuel at a (0 to 4), fly once it has ended (the fuel it reads: 4 +
// epsilon to 9 + epsilon).
TEST(HillClimbing, FindsThePlanThroughTheRefuel) {
  const auto domain = pddl::parse_domain(kPlaneDomain, "plane.pddl");
  const auto problem = pddl::parse_problem(kEmptyTank, "p.pddl", domain);
  const auto r = solve(domain, problem, "hill");
  ASSERT_TRUE(r.has_plan()) << r.message;
  ASSERT_EQ(r.plan->steps.size(), 2U);
  EXPECT_EQ(r.plan->steps[0].action, "refuel");
  EXPECT_EQ(r.plan->steps[1].action, "fly");
  EXPECT_NEAR(r.makespan, 9.0 + kEpsilon, 1e-6);
}

// Hill climbing and the search by actions take states for one that differ
// in when their actions end, and so cannot prove that no plan exists: their
// giving up is "no plan found", never "unsolvable". Three jobs, two tokens
// that each job uses up.
TEST(HillClimbing, GivingUpIsNoProof) {
  const auto domain = pddl::parse_domain(R"(
(define (domain token) (:requirements :typing :durative-actions)
  (:types job token)
  (:predicates (free ?k - token) (done ?j - job))
  (:durative-action work :parameters (?j - job ?k - token) :duration (= ?duration 1)
    :condition (at start (free ?k)) :effect (and (at start (not (free ?k))) (at end (done ?j)))))
)",
                                         "token.pddl");
  const auto problem = pddl::parse_problem(
      "(define (problem t) (:domain token) (:objects j1 j2 j3 - job k1 k2 - token) (:init (free k1) (free k2)) "
      "(:goal (and (done j1) (done j2) (done j3))))",
      "t.pddl", domain);
  for (const char* phases : {"hill", "greedy:3", "concurrent:3", "hill,greedy:3"}) {
    const auto r = solve(domain, problem, phases);
    EXPECT_EQ(r.status, PlanStatus::NoPlanInTime) << phases << ": " << r.message;
  }
  EXPECT_EQ(solve(domain, problem, "hill,first:5").status, PlanStatus::Unsolvable);
}

}  // namespace
}  // namespace mba::planner
