#include "reactive/planned_action.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace mba::reactive {

const char* to_string(ActionKind kind) {
  switch (kind) {
    case ActionKind::Goto: return "goto";
    case ActionKind::GetMessage: return "get-message";
    case ActionKind::GiveMessage: return "give-message";
    case ActionKind::Guard: return "guard";
  }
  return "?";
}

std::string PlannedAction::describe() const {
  if (kind == ActionKind::Goto) return fmt::format("goto {}", place);
  return fmt::format("{} {} at {}", to_string(kind), goal, place);
}

std::vector<PlannedAction> to_actions(const pddl::Plan& plan, double origin) {
  std::vector<PlannedAction> out;
  for (const auto& s : plan.steps) {
    PlannedAction a;
    a.start = origin + s.time;
    a.duration = s.duration.value_or(0.0);
    // The argument order of domains/mba/domain.pddl.
    if (s.action == "goto" && s.args.size() == 3) {
      a.kind = ActionKind::Goto;
      a.place = s.args[2];
    } else if ((s.action == "get-message" || s.action == "give-message" || s.action == "guard") && s.args.size() == 3) {
      a.kind = s.action == "guard"         ? ActionKind::Guard
               : s.action == "get-message" ? ActionKind::GetMessage
                                           : ActionKind::GiveMessage;
      a.goal = s.args[1];
      a.place = s.args[2];
    } else {
      throw std::invalid_argument(fmt::format("{} is not an action of the robot domain", s.signature()));
    }
    out.push_back(std::move(a));
  }
  // A Goto serves the goal of what the robot does where it arrives.
  for (std::size_t i = out.size(); i-- > 0;)
    if (out[i].kind == ActionKind::Goto && i + 1 < out.size()) out[i].goal = out[i + 1].goal;
  return out;
}

}  // namespace mba::reactive
