#pragma once

#include <string>

#include "application/application.hpp"
#include "reactive/planned_action.hpp"

namespace mba::app {

// A planned action as the robot does it: its role, the place it happens at
// (a move's destination), and its meaning in the application.
struct RobotAction {
  const ActionMeaning* meaning = nullptr;
  std::string place;

  [[nodiscard]] bool is_move() const { return meaning->role == ActionMeaning::Role::Move; }
};

// Throws std::invalid_argument for an action the application gives no
// meaning (the plan is not of its domain).
[[nodiscard]] RobotAction read_action(const PlanningModel& model, const reactive::PlannedAction& action);

}  // namespace mba::app
