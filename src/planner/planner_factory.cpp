#include "planner/planner_factory.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "planner/builtin_planner.hpp"
#include "planner/external_planner.hpp"

namespace mba::planner {

namespace {

bool known_engine(const std::string& engine) {
  return engine == "builtin" || engine == "external" || external_preset(engine).has_value();
}

}  // namespace

std::unique_ptr<Planner> make_planner(const PlannerChoice& choice) {
  if (choice.engine == "builtin") return std::make_unique<BuiltinPlanner>();
  if (choice.engine == "external") {
    if (choice.command.empty())
      throw std::invalid_argument("an external planner needs a command, e.g. \"popf {domain} {problem}\"");
    return std::make_unique<ExternalPlanner>(
        ExternalPlannerConfig{choice.command, "external", choice.separation.value_or(0.01)});
  }
  if (auto preset = external_preset(choice.engine)) {
    if (!choice.command.empty()) preset->command = choice.command;
    if (choice.separation) preset->separation = *choice.separation;
    return std::make_unique<ExternalPlanner>(*preset);
  }
  throw std::invalid_argument(fmt::format("unknown planner '{}' (expected builtin, external, or one of {})",
                                          choice.engine, external_preset_names()));
}

std::unique_ptr<Planner> make_planner(const PlannerChoice& choice, const PlannerMaker& others) {
  if (!known_engine(choice.engine) && others) {
    if (auto made = others(choice)) return made;
  }
  // The one engine made elsewhere that users name: say why it is missing.
  if (choice.engine == "remote")
    throw std::invalid_argument("planner 'remote' (mba planner serve, on the network) is not available in this run");
  return make_planner(choice);  // the known ones, or the error that lists them
}

}  // namespace mba::planner
