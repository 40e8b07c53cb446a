#include <gtest/gtest.h>

#include "paper_problems/robot_problem.hpp"
#include "pddl/ground_task.hpp"
#include "pddl/parser.hpp"
#include "planner/sequential_bound.hpp"
#include "planner/window_tour.hpp"
#include "robot_test_worlds.hpp"

namespace mba::planner {
namespace {

using namespace mba::paper;

using testing::robot_domain;

// The shortest travel from p1 to p3 goes through p2.
RobotWorld line_world() { return testing::line_with_long_direct_way(); }

TEST(LocationGraph, FindsTheRobotsPlacesAndTheShortestTravel) {
  const auto domain = robot_domain();
  const auto problem =
      make_robot_problem(domain, line_world(), RobotNow{"p1", 0.0}, {{DeliveryGoal{"m1", "p2", "p3"}}, {}});
  const auto task = pddl::ground(domain, problem);
  const SequentialBound bound(task);
  const auto& graph = bound.locations();
  ASSERT_TRUE(graph.has_value());
  EXPECT_EQ(graph->size(), 3U);
  const auto place = [&](const char* name) {
    for (std::size_t i = 0; i < task.atom_names.size(); ++i)
      if (task.atom_names[i] == name) return graph->place_of_atom(static_cast<int>(i));
    return -2;
  };
  const int p1 = place("(at r p1)");
  const int p3 = place("(at r p3)");
  ASSERT_GE(p1, 0);
  ASSERT_GE(p3, 0);
  EXPECT_EQ(place("(idle r)"), -1);
  EXPECT_DOUBLE_EQ(graph->travel(p1, p3), 20.0);  // by p2, not the 50 of the direct way
  EXPECT_EQ(graph->where(task.initial, {}), p1);
}

TEST(LocationGraph, IsNotFoundWhereNothingMovesOneAtATime) {
  const auto domain = pddl::parse_domain(R"(
(define (domain lamps) (:requirements :durative-actions)
  (:predicates (on) (off))
  (:durative-action switch :parameters () :duration (= ?duration 1)
    :condition (at start (off)) :effect (and (at start (not (off))) (at end (on)))))
)",
                                         "lamps.pddl");
  const auto problem =
      pddl::parse_problem("(define (problem p) (:domain lamps) (:init (off)) (:goal (on)))", "p.pddl", domain);
  const auto task = pddl::ground(domain, problem);
  EXPECT_FALSE(SequentialBound(task).locations().has_value());
}

// A mark that moves delete and nothing adds (the Challenge's (fresh ?r):
// the robot has not moved yet) is no place: the places are still found.
TEST(LocationGraph, AMarkThatOnlyMovesDeleteIsNoPlace) {
  const auto domain = pddl::parse_domain(R"(
(define (domain marked) (:requirements :typing :durative-actions :negative-preconditions :equality)
  (:types place)
  (:predicates (at ?p - place) (fresh) (idle) (done ?p - place))
  (:durative-action go :parameters (?a ?b - place) :duration (= ?duration 5)
    :condition (and (at start (at ?a)) (at start (idle)) (at start (not (= ?a ?b))))
    :effect (and (at start (not (at ?a))) (at start (not (idle))) (at start (not (fresh)))
                 (at end (at ?b)) (at end (idle))))
  (:durative-action work :parameters (?p - place) :duration (= ?duration 1)
    :condition (and (at start (at ?p)) (at start (idle)))
    :effect (and (at start (not (idle))) (at end (idle)) (at end (done ?p)))))
)",
                                         "marked.pddl");
  const auto problem = pddl::parse_problem(
      "(define (problem p) (:domain marked) (:objects a b c - place) (:init (at a) (idle) (fresh)) (:goal (done c)))",
      "p.pddl", domain);
  const auto task = pddl::ground(domain, problem);
  const SequentialBound bound(task);
  ASSERT_TRUE(bound.locations().has_value());
  EXPECT_EQ(bound.locations()->size(), 3U) << "a, b and c; not (fresh)";
}

TEST(WindowTour, AddsTravelBetweenJobsAndWaitsForWindows) {
  const auto domain = robot_domain();
  const auto problem = make_robot_problem(domain, line_world(), RobotNow{"p1", 0.0}, {});
  const auto task = pddl::ground(domain, problem);
  const SequentialBound bound(task);
  const auto& graph = *bound.locations();
  const auto place = [&](const char* name) {
    for (std::size_t i = 0; i < task.atom_names.size(); ++i)
      if (task.atom_names[i] == name) return graph.place_of_atom(static_cast<int>(i));
    return -1;
  };
  const int p1 = place("(at r p1)");
  const int p2 = place("(at r p2)");
  const int p3 = place("(at r p3)");
  // Jobs of 5 s at p3 (action 0) and p2 (action 1).
  const TourJob jobs[] = {{p3, 5.0, 0}, {p2, 5.0, 1}};
  const auto anytime = [](int, double arrival, double) { return arrival; };
  // p2 first: 10 + 5, then 10 + 5 to p3. (p3 first would take 20 + 5 + 10 + 5.)
  EXPECT_DOUBLE_EQ(earliest_tour_end(graph, p1, 0.0, jobs, anytime), 30.0);
  // Busy for 7 s before it can leave.
  EXPECT_DOUBLE_EQ(earliest_tour_end(graph, p1, 7.0, jobs, anytime), 37.0);
  // p2's window opens at 100: p3 first (done at 25), then wait at p2 for
  // 100 and end at 105; p2 first would end at 120.
  const auto p2_opens_at_100 = [](int action, double arrival, double) {
    return action == 1 ? std::max(arrival, 100.0) : arrival;
  };
  EXPECT_DOUBLE_EQ(earliest_tour_end(graph, p1, 0.0, jobs, p2_opens_at_100), 105.0);
  // A window no arrival fits: no tour, a dead end.
  const auto p3_never = [](int action, double arrival, double) { return action == 0 ? kUnreachable : arrival; };
  EXPECT_EQ(earliest_tour_end(graph, p1, 0.0, jobs, p3_never), kUnreachable);
  EXPECT_DOUBLE_EQ(earliest_tour_end(graph, p1, 3.0, {}, anytime), 3.0);
}

}  // namespace
}  // namespace mba::planner
