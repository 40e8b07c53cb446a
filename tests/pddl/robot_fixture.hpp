#pragma once

#include <string>

#include "pddl/parser.hpp"

namespace mba::pddl::testing {

// The robot domain of domains/mba and a three-waypoint problem on it:
// p1 -10 m- p2 -20 m- p3 (30 m p1 to p3), speed 1 m/s, messages take 2 s,
// message m1 from p2 to p3, a 50 s Guard at p1 whose window is [100, 200].
inline Domain robot_domain() { return load_domain(std::string(MBA_SOURCE_DIR) + "/domains/mba/domain.pddl"); }

inline const char* kSmallProblem = R"(
(define (problem small) (:domain mba)
  (:objects r - robot p1 p2 p3 - waypoint m1 - message g1 - guard)
  (:init (at r p1) (idle r) (= (carried r) 0) (= (capacity r) 1)
         (message-at m1 p2) (message-for m1 p3) (guard-at g1 p1)
         (= (distance p1 p2) 10) (= (distance p2 p1) 10)
         (= (distance p2 p3) 20) (= (distance p3 p2) 20)
         (= (distance p1 p3) 30) (= (distance p3 p1) 30)
         (= (speed r) 1) (= (message-time) 2) (= (guard-duration g1) 50) (= (travelled) 0)
         (at 100 (guard-open g1)) (at 200 (not (guard-open g1))))
  (:goal (and (delivered m1) (guarded g1)))
  (:metric minimize (+ (total-time) (* 0.001 (travelled)))))
)";

inline Problem small_problem(const Domain& domain) { return parse_problem(kSmallProblem, "small.pddl", domain); }

}  // namespace mba::pddl::testing
