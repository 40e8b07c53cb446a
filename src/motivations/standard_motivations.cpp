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
                                   std::vector<UserRequest> requests, planner::PlannerMaker planners,
                                   RequestInbox* inbox) {
  registry.add(
      "Survive",
      [&world](const PluginConfig& c) -> std::unique_ptr<Motivation> { return std::make_unique<Survive>(c, &world); },
      {"S"}, "recommends Avoid; recharges when the battery runs low or would barely reach the dock");
  registry.add(
      "Obey",
      [requests, &world, inbox](const PluginConfig&) -> std::unique_ptr<Motivation> {
        return std::make_unique<Obey>(requests, world, inbox);
      },
      {"O"}, "turns the user's requests into tasks: the scenario's, and with an inbox those that arrive");
  registry.add<Explore>("Explore", {"E"}, "Explore, Localize, and Wander when idle");
  registry.add(
      "Rest",
      [&world](const PluginConfig& c) -> std::unique_ptr<Motivation> {
        return std::make_unique<RestMotivation>(world, c);
      },
      {"R"}, "stays where a task needs the robot: guards, messages, charging");
  registry.add(
      "Select Task",
      [&world](const PluginConfig& c) -> std::unique_ptr<Motivation> { return std::make_unique<SelectTask>(world, c); },
      {"ST"}, "proceeds to the nearest high-level task's next location");
  registry.add(
      "Navigate",
      [&world](const PluginConfig& c) -> std::unique_ptr<Motivation> { return std::make_unique<Navigate>(world, c); },
      {"N"}, "plans paths for ProceedTo tasks and submits their Goto legs");
  registry.add(
      "Plan",
      [&world, planners = std::move(planners)](const PluginConfig& c) -> std::unique_ptr<Motivation> {
        return std::make_unique<PlanMotivation>(world, c, planners);
      },
      {"P"}, "the reactive planner (Algorithm 1) over a PDDL planner: ProceedTo and Rest as the plan says");
}

}  // namespace mba
