#include "planner/planner_factory.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "planner/builtin_planner.hpp"
#include "planner/external_planner.hpp"

namespace mba::planner {

std::unique_ptr<Planner> make_planner(const PlannerChoice& choice) {
  if (choice.engine == "builtin") return std::make_unique<BuiltinPlanner>();
  if (choice.engine == "external") {
    if (choice.command.empty())
      throw std::invalid_argument("an external planner needs a command, e.g. \"popf {domain} {problem}\"");
    return std::make_unique<ExternalPlanner>(ExternalPlannerConfig{choice.command, "external"});
  }
  if (auto preset = external_preset(choice.engine)) {
    if (!choice.command.empty()) preset->command = choice.command;
    return std::make_unique<ExternalPlanner>(*preset);
  }
  throw std::invalid_argument(fmt::format("unknown planner '{}' (expected builtin, external, or one of {})",
                                          choice.engine, external_preset_names()));
}

}  // namespace mba::planner
