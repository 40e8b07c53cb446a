#pragma once

#include <cstdint>

#include "paper_problems/robot_problem.hpp"

namespace mba::paper {

// A random robot problem of the paper's kind, for benchmarks and tests:
// waypoints scattered over an office-sized floor (straight-line distances),
// deliveries between random waypoints, Guards with windows spread over time.
struct RobotInstance {
  RobotWorld world;
  RobotNow now;
  RobotGoals goals;
};

struct RobotInstanceShape {
  int waypoints = 8;
  int deliveries = 1;
  int guards = 1;
  std::uint32_t seed = 1;
};

RobotInstance make_robot_instance(const RobotInstanceShape& shape);

}  // namespace mba::paper
