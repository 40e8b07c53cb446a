#include "motivations/standard_motivations.hpp"

#include "motivations/explore.hpp"
#include "motivations/navigate.hpp"
#include "motivations/obey.hpp"
#include "motivations/plan_motivation.hpp"
#include "motivations/rest.hpp"
#include "motivations/select_task.hpp"
#include "motivations/survive.hpp"

namespace mba {

void register_standard_motivations(MotivationRegistry& registry, const WorldModel& world,
                                   std::vector<UserRequest> requests, const planner::EngineRegistry* engines,
                                   RequestInbox* inbox) {
  registry.add(
      "Survive", [&world](Settings& s) -> std::unique_ptr<Motivation> { return std::make_unique<Survive>(s, &world); },
      {"S"}, "recommends Avoid; recharges when the battery runs low or would barely reach the dock");
  registry.add(
      "Obey",
      [requests, &world, inbox](Settings&) -> std::unique_ptr<Motivation> {
        return std::make_unique<Obey>(requests, world, inbox);
      },
      {"O"}, "turns the user's requests into tasks: the scenario's, and with an inbox those that arrive");
  registry.add<Explore>("Explore", {"E"}, "Explore, Localize, and Wander when idle");
  registry.add(
      "Rest",
      [&world](Settings& s) -> std::unique_ptr<Motivation> { return std::make_unique<RestMotivation>(world, s); },
      {"R"}, "stays where a task needs the robot: guards, messages, charging");
  registry.add(
      "Select Task",
      [&world](Settings& s) -> std::unique_ptr<Motivation> { return std::make_unique<SelectTask>(world, s); }, {"ST"},
      "proceeds to the nearest high-level task's next location");
  registry.add(
      "Navigate", [&world](Settings& s) -> std::unique_ptr<Motivation> { return std::make_unique<Navigate>(world, s); },
      {"N"}, "plans paths for ProceedTo tasks and submits their Goto legs");
  registry.add(
      "Plan",
      [&world, engines](Settings& s) -> std::unique_ptr<Motivation> {
        return std::make_unique<PlanMotivation>(world, s, engines);
      },
      {"P"}, "the reactive planner (Algorithm 1) over a PDDL planner: ProceedTo and Rest as the plan says");
}

}  // namespace mba
