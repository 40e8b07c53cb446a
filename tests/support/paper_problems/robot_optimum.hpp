#pragma once

#include "paper_problems/robot_instances.hpp"

namespace mba::paper {

// The optimal makespan, independently of any planner: a dynamic programme
// over (tasks done, message carried, where the robot is) keeping the earliest
// time, which is exact because the robot may always wait. Ignores the
// planner's epsilon separations. Returns infinity when no order meets every
// window. Exponential in the number of tasks: milliseconds at 12 tasks,
// seconds at 16, and at 24 (18 deliveries, 6 Guards) a few minutes and about
// 7 GB. Throws std::invalid_argument beyond 26 tasks.
double optimal_makespan(const RobotInstance& instance);

}  // namespace mba::paper
