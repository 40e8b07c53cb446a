#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pddl/plan.hpp"

namespace mba::reactive {

enum class ActionKind { Goto, GetMessage, GiveMessage, Guard };

const char* to_string(ActionKind kind);

// One step of the plan P, in mission time: the action a that the Plan
// motivation turns into recommendations.
struct PlannedAction {
  ActionKind kind = ActionKind::Goto;
  std::string place;  // where it happens (a Goto's destination)
  std::string goal;   // the goal it serves: its own, or for a Goto the next step's
  // A Guard standing for several at one place whose periods overlap: all
  // of them, `goal` first (make_robot_problem merges them).
  std::vector<std::string> guards;
  double start = 0.0;     // planned, mission seconds
  double duration = 0.0;  // planned

  [[nodiscard]] double end() const { return start + duration; }
  [[nodiscard]] std::string describe() const;  // "goto p6", "guard g1 at p6"
};

// The robot domain's plan as actions in mission time, `origin` being the
// mission time of the plan's zero. A step of an unknown action is an error
// (std::invalid_argument): the plan is not one of this domain.
std::vector<PlannedAction> to_actions(const pddl::Plan& plan, double origin);

}  // namespace mba::reactive
