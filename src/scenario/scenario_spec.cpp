#include "scenario/scenario_spec.hpp"

namespace mba {

const nlohmann::json& planner_settings(const ScenarioSpec& spec) {
  static const nlohmann::json kNone = nlohmann::json::object();
  const auto it = spec.motivations.find(kPlannerPart);
  return it == spec.motivations.end() ? kNone : *it;
}

nlohmann::json& planner_settings(ScenarioSpec& spec) {
  nlohmann::json& plan = spec.motivations[std::string{kPlannerPart}];
  if (plan.is_null()) plan = nlohmann::json::object();
  return plan;
}

void set_planner(ScenarioSpec& spec, bool on) { planner_settings(spec)["enabled"] = on; }

}  // namespace mba
