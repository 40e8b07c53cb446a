#include "application/robot_action.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace mba::app {

RobotAction read_action(const PlanningModel& model, const reactive::PlannedAction& action) {
  const ActionMeaning* meaning = model.meaning_of(action.step.action);
  if (meaning == nullptr || meaning->place >= action.step.args.size())
    throw std::invalid_argument(
        fmt::format("{} is not an action of the domain {}", action.step.signature(), model.domain.name));
  return {meaning, action.step.args[meaning->place]};
}

}  // namespace mba::app
