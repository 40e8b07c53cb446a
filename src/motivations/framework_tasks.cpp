#include "motivations/framework_tasks.hpp"

#include <fmt/format.h>

#include "io/file_error.hpp"

namespace mba::tasks {

void register_framework_tasks(TaskTypeRegistry& types) {
  const auto s = [](std::string_view v) { return std::string{v}; };
  types.add({s(kAvoid), "A", {}, true, "navigate safely, avoiding obstacles (Survive)"});
  types.add({s(kExplore), "E", {}, false, "discover the environment (Explore)"});
  types.add({s(kGoto),
             "G2",
             {{"target", ParamKind::Point, true, true}, {"tolerance", ParamKind::Number, false, false}},
             true,
             "move to a point of the map (Navigate)",
             false});
  types.add({s(kLocalize), "L", {}, true, "localize on the map (Explore)"});
  types.add({s(kProceedTo),
             "P",
             {{"destination", ParamKind::Waypoint, true, true}},
             false,
             "go to a destination (Select Task, Plan)"});
  types.add(
      {s(kRest), "R", {{"area", ParamKind::Waypoint, false, true}}, true, "stay where the robot is (Rest, Plan)"});
  types.add({s(kWander), "W", {}, true, "move about at random (Explore)"});
  types.add({s(kRecharge), "C", {}, false, "go to the dock and charge (Survive)"});
}

void register_tasks(TaskTypeRegistry& types, const app::Application& application) {
  register_framework_tasks(types);
  for (const app::TaskType& t : application.types) {
    try {
      types.add(t.info);
    } catch (const std::invalid_argument& e) {
      throw FileError(application.file, t.line, 0, fmt::format("task type {}: {}", t.info.name, e.what()));
    }
  }
}

}  // namespace mba::tasks
