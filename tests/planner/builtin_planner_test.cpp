#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "paper_problems/robot_instances.hpp"
#include "paper_problems/robot_optimum.hpp"
#include "paper_problems/robot_problem.hpp"
#include "pddl/ground_task.hpp"
#include "pddl/parser.hpp"
#include "pddl/validator.hpp"
#include "planner/builtin_planner.hpp"
#include "planner/search_phases.hpp"
#include "robot_test_worlds.hpp"

namespace mba::planner {
namespace {

using namespace mba::paper;

using namespace std::chrono_literals;

using testing::robot_domain;

PlanResult solve(const pddl::Domain& d, const pddl::Problem& p, bool anytime = true,
                 std::chrono::milliseconds limit = 5000ms, const std::string& phases = "") {
  SearchOptions options;
  if (!phases.empty()) options.phases = parse_search_phases(phases);
  BuiltinPlanner planner(options);
  return planner.plan(PlanRequest{&d, &p, limit, anytime}, std::stop_token{});
}

// Small robot problems whose optimum the dynamic programme computes
// independently; the planner must prove the same optimum (up to its epsilon
// separations, 0.02 s per step) and every plan must validate.
TEST(BuiltinPlanner, FindsTheIndependentlyComputedOptimum) {
  const auto domain = robot_domain();
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    const auto inst = make_robot_instance({5, 2, 1, seed});
    const auto problem = make_robot_problem(domain, inst.world, inst.now, inst.goals);
    const double optimum = optimal_makespan(inst);
    const auto r = solve(domain, problem);
    ASSERT_TRUE(r.has_plan()) << "seed " << seed << ": " << r.message;
    EXPECT_EQ(r.status, PlanStatus::SolvedOptimal) << "seed " << seed;
    EXPECT_GE(r.makespan, optimum - 1e-6) << "seed " << seed;
    EXPECT_LE(r.makespan, optimum + 0.02 * static_cast<double>(r.plan->steps.size()) + 1e-6) << "seed " << seed;
    const auto check = pddl::validate(pddl::ground(domain, problem), *r.plan);
    EXPECT_TRUE(check.valid) << check.describe();
  }
}

TEST(BuiltinPlanner, WaitsForATimedLiteralToOpenAWindow) {
  const auto domain = robot_domain();
  RobotWorld world{{"p1", "p2"}, {{0, 10}, {10, 0}}, 1.0, 2.0};
  const auto problem =
      make_robot_problem(domain, world, RobotNow{"p1", 0.0}, {{}, {GuardGoal{"g", "p2", 100, 50, 200}}});
  const auto r = solve(domain, problem);
  ASSERT_TRUE(r.has_plan()) << r.message;
  EXPECT_EQ(r.status, PlanStatus::SolvedOptimal);
  ASSERT_EQ(r.plan->steps.size(), 2U);
  EXPECT_EQ(r.plan->steps[1].action, "guard");
  // The window opens at 100; the guard reads it, so it starts one epsilon later.
  EXPECT_NEAR(r.plan->steps[1].time, 100.02, 1e-9);
  EXPECT_NEAR(r.makespan, 150.02, 1e-9);
}

TEST(BuiltinPlanner, RebasesAbsoluteTimesToNow) {
  const auto domain = robot_domain();
  RobotWorld world{{"p1", "p6"}, {{0, 10}, {10, 0}}, 1.0, 2.0};
  // Planning at 10:00 for a window that opens at 26:29.
  const auto problem = make_robot_problem(domain, world, RobotNow{"p1", 600.0},
                                          {{}, {GuardGoal{"g", "p6", 26 * 60 + 29, 200, 26 * 60 + 29 + 260}}});
  ASSERT_EQ(problem.timed_literals.size(), 2U);
  EXPECT_DOUBLE_EQ(problem.timed_literals[0].time, 989.0);
  EXPECT_DOUBLE_EQ(problem.timed_literals[1].time, 1249.0);
}

TEST(BuiltinPlanner, ReportsAMissedWindowAsUnsolvable) {
  const auto domain = robot_domain();
  RobotWorld world{{"p1", "p2"}, {{0, 100}, {100, 0}}, 1.0, 2.0};
  // 100 s away, but the window closes 80 s from now.
  const auto problem = make_robot_problem(domain, world, RobotNow{"p1", 0.0}, {{}, {GuardGoal{"g", "p2", 0, 30, 80}}});
  const auto r = solve(domain, problem);
  EXPECT_EQ(r.status, PlanStatus::Unsolvable);
  EXPECT_FALSE(r.has_plan());
}

// Two one-minute Guards at two places, both to be done within the next 100
// s: each fits alone, which is all the relaxed planning graph checks, but
// not one after the other. The deadline check sees it at the first state.
TEST(BuiltinPlanner, SeesThatOneAtATimeGuardsCannotAllFitTheirWindows) {
  const auto domain = robot_domain();
  RobotWorld world{{"p1", "p2", "p3"}, {{0, 5, 5}, {5, 0, 5}, {5, 5, 0}}, 1.0, 2.0};
  const auto problem = make_robot_problem(domain, world, RobotNow{"p1", 0.0},
                                          {{}, {GuardGoal{"g1", "p2", 0, 60, 100}, GuardGoal{"g2", "p3", 0, 60, 100}}});
  const auto r = solve(domain, problem);
  EXPECT_EQ(r.status, PlanStatus::Unsolvable);
  EXPECT_EQ(r.statistics.expanded, 0U);
}

// Two 10-s Guards at p2 and p3, both due within 40 s: the work (20 s)
// fits, and each place is 10 s away, but going from one to the other takes
// 20 s more (by p1), so no order makes it. Only the tour of the places,
// with the travel between them, sees that at the first state.
TEST(BuiltinPlanner, CountsTheTravelBetweenGuardsThatAreDueSoon) {
  const auto domain = robot_domain();
  RobotWorld world{{"p1", "p2", "p3"}, {{0, 10, 10}, {10, 0, 90}, {10, 90, 0}}, 1.0, 2.0};
  const auto problem = make_robot_problem(domain, world, RobotNow{"p1", 0.0},
                                          {{}, {GuardGoal{"g2", "p2", 0, 10, 40}, GuardGoal{"g3", "p3", 0, 10, 40}}});
  const auto r = solve(domain, problem);
  EXPECT_EQ(r.status, PlanStatus::Unsolvable);
  EXPECT_EQ(r.statistics.expanded, 0U);
  // With 15 s more for the second one it is solved, by p1, in the 50 s the tour counts.
  const auto later = make_robot_problem(domain, world, RobotNow{"p1", 0.0},
                                        {{}, {GuardGoal{"g2", "p2", 0, 10, 40}, GuardGoal{"g3", "p3", 0, 10, 55}}});
  const auto solved = solve(domain, later);
  ASSERT_TRUE(solved.has_plan()) << solved.message;
  EXPECT_NEAR(solved.makespan, 50.0, 0.2);
}

// A beam that never has to leave a state out searches the whole space: on a
// small problem it proves the same optimum as the dynamic programme.
TEST(BuiltinPlanner, AWideEnoughBeamProvesTheOptimum) {
  const auto domain = robot_domain();
  const auto inst = make_robot_instance({6, 3, 1, 2});
  const auto problem = make_robot_problem(domain, inst.world, inst.now, inst.goals);
  const auto r = solve(domain, problem, true, 5000ms, "beam:100000");
  ASSERT_TRUE(r.has_plan()) << r.message;
  EXPECT_EQ(r.status, PlanStatus::SolvedOptimal);
  EXPECT_LE(r.makespan, optimal_makespan(inst) + 0.02 * static_cast<double>(r.plan->steps.size()) + 1e-6);
}

// A beam of two on 16 tasks in a small office loses every state that could
// still meet the Guards; that is not a proof that no plan exists.
TEST(BuiltinPlanner, ABeamThatFindsNothingDoesNotCallTheProblemUnsolvable) {
  const auto domain = robot_domain();
  const auto inst = make_robot_instance({8, 12, 4, 1});
  const auto problem = make_robot_problem(domain, inst.world, inst.now, inst.goals);
  const auto narrow = solve(domain, problem, true, 5000ms, "beam:2");
  ASSERT_FALSE(narrow.has_plan());
  EXPECT_EQ(narrow.status, PlanStatus::NoPlanInTime);
  EXPECT_THAT(narrow.message, ::testing::HasSubstr("none of them complete"));
  // The default schedule goes on to greedy search and finds one.
  EXPECT_TRUE(solve(domain, problem, false).has_plan());
}

const char* kMatchDomain = R"(
(define (domain cellar) (:requirements :durative-actions)
  (:predicates (light) (unused) (mended) (handfree))
  (:durative-action light-match :parameters () :duration (= ?duration 5)
    :condition (at start (unused))
    :effect (and (at start (not (unused))) (at start (light)) (at end (not (light)))))
  (:durative-action mend-fuse :parameters () :duration (= ?duration 3)
    :condition (and (at start (handfree)) (over all (light)))
    :effect (and (at start (not (handfree))) (at end (mended)) (at end (handfree)))))
)";

// Mending needs light over all, which only a burning match gives: the two
// actions must overlap.
TEST(BuiltinPlanner, SchedulesActionsThatMustRunConcurrently) {
  const auto domain = pddl::parse_domain(kMatchDomain, "cellar.pddl");
  const auto problem = pddl::parse_problem(
      "(define (problem c) (:domain cellar) (:init (unused) (handfree)) (:goal (mended)))", "c.pddl", domain);
  const auto r = solve(domain, problem);
  ASSERT_TRUE(r.has_plan()) << r.message;
  EXPECT_EQ(r.status, PlanStatus::SolvedOptimal);
  ASSERT_EQ(r.plan->steps.size(), 2U);
  EXPECT_EQ(r.plan->steps[0].action, "light-match");
  // Mending reads the light only over all (the open interval after its
  // start), so it may start with the match; it must end while it burns.
  EXPECT_NEAR(r.plan->steps[1].time, 0.0, 1e-9);
  EXPECT_LT(r.plan->steps[1].end(), r.plan->steps[0].end());
  EXPECT_NEAR(r.makespan, 5.0, 1e-9);
}

TEST(BuiltinPlanner, ProvesUnsolvableWhenNothingReachesTheGoal) {
  const auto domain = pddl::parse_domain(kMatchDomain, "cellar.pddl");
  // No match: no light, no mending.
  const auto problem = pddl::parse_problem("(define (problem c) (:domain cellar) (:init (handfree)) (:goal (mended)))",
                                           "c.pddl", domain);
  EXPECT_EQ(solve(domain, problem).status, PlanStatus::Unsolvable);
}

// Without anytime the search ends with the phase that finds a first plan
// (a beam runs to its end, so that plan is the best it saw).
TEST(BuiltinPlanner, StopsAfterThePhaseThatFindsAPlanUnlessAnytime) {
  const auto domain = robot_domain();
  const auto inst = make_robot_instance({8, 5, 1, 3});
  const auto problem = make_robot_problem(domain, inst.world, inst.now, inst.goals);
  const auto first = solve(domain, problem, false);
  ASSERT_TRUE(first.has_plan());
  EXPECT_GE(first.statistics.plans_found, 1U);
  EXPECT_EQ(first.status, PlanStatus::Solved);
  const auto best = solve(domain, problem, true);
  ASSERT_TRUE(best.has_plan());
  EXPECT_EQ(best.status, PlanStatus::SolvedOptimal);
  EXPECT_LT(first.statistics.expanded, best.statistics.expanded);
  EXPECT_LE(best.makespan, first.makespan + 1e-9);
  ASSERT_TRUE(best.statistics.best_plan_seconds.has_value());
  EXPECT_GE(*best.statistics.best_plan_seconds, *best.statistics.first_plan_seconds);
}

// A narrow beam (of eight) leaves the task order far from the best;
// polishing reorders it into a plan much nearer the optimum, valid, and
// never below it.
TEST(BuiltinPlanner, PolishingTheOrderOfTasksImprovesAPlan) {
  const auto domain = robot_domain();
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    const auto inst = make_robot_instance({16, 9, 3, seed});
    const auto problem = make_robot_problem(domain, inst.world, inst.now, inst.goals);
    const auto with = [&](bool polish) {
      SearchOptions options;
      options.phases = parse_search_phases("beam:8");
      options.polish = polish;
      BuiltinPlanner planner(options);
      return planner.plan(PlanRequest{&domain, &problem, std::chrono::seconds(20), true}, std::stop_token{});
    };
    const auto greedy = with(false);
    const auto polished = with(true);
    ASSERT_TRUE(greedy.has_plan() && polished.has_plan()) << "seed " << seed;
    const double optimum = optimal_makespan(inst);
    EXPECT_LT(polished.makespan, greedy.makespan - 1.0) << "seed " << seed;
    EXPECT_GE(polished.makespan, optimum - 1e-6) << "seed " << seed;
    const auto check = pddl::validate(pddl::ground(domain, problem), *polished.plan);
    EXPECT_TRUE(check.valid) << check.describe();
  }
}

TEST(BuiltinPlanner, ACancelledCallReturnsCancelled) {
  const auto domain = robot_domain();
  const auto inst = make_robot_instance({30, 12, 4, 1});
  const auto problem = make_robot_problem(domain, inst.world, inst.now, inst.goals);
  std::stop_source stop;
  stop.request_stop();
  BuiltinPlanner planner;
  const auto r = planner.plan(PlanRequest{&domain, &problem, 5000ms, true}, stop.get_token());
  // Cancelled at once: either before any plan, or with the plan found so far.
  EXPECT_TRUE(r.status == PlanStatus::Cancelled || r.status == PlanStatus::Solved) << to_string(r.status);
  EXPECT_LT(r.statistics.total_seconds, 1.0);
}

TEST(BuiltinPlanner, TheTimeLimitCoversGrounding) {
  // One action over six of 40 objects: 4 billion instances, hours of grounding.
  const auto domain = pddl::parse_domain(R"((define (domain wide) (:requirements :typing)
      (:types thing) (:predicates (done))
      (:action touch :parameters (?a ?b ?c ?d ?e ?f - thing) :precondition (and) :effect (done))))",
                                         "wide.pddl");
  std::string objects;
  for (int i = 0; i < 40; ++i) objects += fmt::format(" o{}", i);
  const auto problem = pddl::parse_problem(
      fmt::format("(define (problem p) (:domain wide) (:objects{} - thing) (:init) (:goal (done)))", objects), "p.pddl",
      domain);
  const auto r = solve(domain, problem, false, 200ms);
  EXPECT_EQ(r.status, PlanStatus::NoPlanInTime);
  EXPECT_THAT(r.message, ::testing::HasSubstr("still being grounded"));
  std::stop_source stop;
  stop.request_stop();
  BuiltinPlanner planner;
  const auto cancelled = planner.plan(PlanRequest{&domain, &problem, 60s, false}, stop.get_token());
  EXPECT_EQ(cancelled.status, PlanStatus::Cancelled);
  EXPECT_THAT(cancelled.message, ::testing::HasSubstr("grounding"));
}

}  // namespace
}  // namespace mba::planner
