#include "motivations/paper_tasks.hpp"

namespace mba::tasks {

void register_paper_tasks(TaskTypeRegistry& types) {
  const auto s = [](std::string_view v) { return std::string{v}; };
  types.add({s(kAvoid), "A", {}, true, "navigate safely, avoiding obstacles (Survive)"});
  types.add({s(kDeliver),
             "D",
             {{"from", ParamKind::Waypoint, true, true},
              {"to", ParamKind::Waypoint, true, true},
              {"stage", ParamKind::Text, false, false},
              {"request", ParamKind::Text, false, false},
              {"priority", ParamKind::Number, false, false}},
             false,
             "get a message at `from` and give it at `to` (Obey)"});
  types.add({s(kExplore), "E", {}, false, "discover the environment (Explore)"});
  types.add({s(kGoto),
             "G2",
             {{"target", ParamKind::Point, true, true}, {"tolerance", ParamKind::Number, false, false}},
             true,
             "move to a point of the map (Navigate)",
             false});
  types.add({s(kGuard),
             "G",
             {{"area", ParamKind::Waypoint, true, true},
              {"start", ParamKind::Time, true, false},
              {"duration", ParamKind::Interval, true, false},
              {"request", ParamKind::Text, false, false},
              {"priority", ParamKind::Number, false, false}},
             false,
             "guard an area from a time for a period (Obey)"});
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

bool is_high_level(std::string_view type) { return type == kGuard || type == kDeliver || type == kRecharge; }

}  // namespace mba::tasks
