#pragma once

// What the planner tests share: the robot domain, and small worlds whose
// answers can be worked out by hand.
#include <string>

#include "paper_problems/robot_problem.hpp"
#include "pddl/parser.hpp"

namespace mba::planner::testing {

inline pddl::Domain robot_domain() {
  return pddl::load_domain(std::string(MBA_SOURCE_DIR) + "/domains/mba/domain.pddl");
}

// Three places on a line, p1 - p2 - p3, 10 m apart, at 1 m/s, and a direct
// way from p1 to p3 of 50 m: going by p2 is quicker.
inline paper::RobotWorld line_with_long_direct_way() {
  return paper::RobotWorld{{"p1", "p2", "p3"}, {{0, 10, 50}, {10, 0, 10}, {50, 10, 0}}, 1.0, 2.0};
}

}  // namespace mba::planner::testing
