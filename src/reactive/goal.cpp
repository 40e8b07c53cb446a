#include "reactive/goal.hpp"

namespace mba::reactive {

planner::RobotGoals to_robot_goals(const std::vector<Goal>& goals) {
  planner::RobotGoals out;
  for (const auto& g : goals) {
    if (const auto* d = std::get_if<planner::DeliveryGoal>(&g.what)) out.deliveries.push_back(*d);
    if (const auto* guard = std::get_if<planner::GuardGoal>(&g.what)) out.guards.push_back(*guard);
  }
  return out;
}

}  // namespace mba::reactive
