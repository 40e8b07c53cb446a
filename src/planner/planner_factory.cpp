#include "planner/planner_factory.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <stdexcept>

#include "io/nearest_name.hpp"
#include "planner/builtin_planner.hpp"
#include "planner/external_planner.hpp"
#include "planner/stop_joined_planner.hpp"

namespace mba::planner {

void EngineRegistry::add(std::string name, std::string help, Maker make) {
  if (find(name) != nullptr)
    throw std::invalid_argument(fmt::format("planner engine '{}' is already registered", name));
  engines_.push_back({std::move(name), std::move(help), std::move(make)});
}

const EngineRegistry::Engine* EngineRegistry::find(std::string_view name) const {
  for (const auto& e : engines_)
    if (e.name == name) return &e;
  return nullptr;
}

namespace {

std::vector<std::string> names_of(const std::vector<EngineRegistry::Engine>& engines) {
  std::vector<std::string> names;
  for (const auto& e : engines) names.push_back(e.name);
  return names;
}

}  // namespace

std::string EngineRegistry::names() const { return fmt::format("{}", fmt::join(names_of(engines_), ", ")); }

std::unique_ptr<Planner> EngineRegistry::make(const PlannerChoice& choice) const {
  const Engine* engine = find(choice.engine);
  if (engine == nullptr)
    throw std::invalid_argument(fmt::format("unknown planner '{}'{} (expected one of: {})", choice.engine,
                                            did_you_mean(choice.engine, names_of(engines_)), names()));
  std::unique_ptr<Planner> made = engine->make(choice);
  if (!stop_.stop_possible()) return made;
  return std::make_unique<StopJoinedPlanner>(std::move(made), stop_);
}

void register_standard_engines(EngineRegistry& registry) {
  registry.add("builtin", "the built-in anytime temporal planner",
               [](const PlannerChoice&) { return std::make_unique<BuiltinPlanner>(); });
  registry.add("external", "a planner program of one's own: command, with {domain}, {problem} and {plan}",
               [](const PlannerChoice& choice) -> std::unique_ptr<Planner> {
                 if (choice.command.empty())
                   throw std::invalid_argument("an external planner needs a command, e.g. \"popf {domain} {problem}\"");
                 return std::make_unique<ExternalPlanner>(
                     ExternalPlannerConfig{choice.command, "external", choice.separation.value_or(0.01)});
               });
  for (const std::string& name : external_preset_list()) {
    registry.add(name, fmt::format("the {} preset: {}", name, external_preset(name)->command),
                 [name](const PlannerChoice& choice) -> std::unique_ptr<Planner> {
                   ExternalPlannerConfig preset = *external_preset(name);
                   if (!choice.command.empty()) preset.command = choice.command;
                   if (choice.separation) preset.separation = *choice.separation;
                   return std::make_unique<ExternalPlanner>(preset);
                 });
  }
}

std::unique_ptr<Planner> make_planner(const PlannerChoice& choice) {
  EngineRegistry standard;
  register_standard_engines(standard);
  return standard.make(choice);
}

}  // namespace mba::planner
