#include "application/application.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "application/paper_application.hpp"

namespace mba::app {

bool is_framework_param(std::string_view name) { return name == "stage" || name == "request" || name == "priority"; }

const Stage* TaskType::stage(std::string_view name) const {
  const auto it = std::ranges::find(recipe, name, &Stage::name);
  return it == recipe.end() ? nullptr : &*it;
}

bool TaskType::has_deadline() const {
  return std::ranges::any_of(
      recipe, [](const Stage& s) { return s.stay.kind == StayRule::Kind::Period || s.closes.has_value(); });
}

const ActionMeaning* PlanningModel::meaning_of(std::string_view action) const {
  const auto it = std::ranges::find(actions, action, &ActionMeaning::action);
  return it == actions.end() ? nullptr : &*it;
}

const TaskType* Application::find(std::string_view type) const {
  const auto it = std::ranges::find(types, type, [](const TaskType& t) { return t.info.name; });
  return it == types.end() ? nullptr : &*it;
}

std::map<std::string, double, std::less<>> constants_with(const Application& app, Settings& settings) {
  auto out = app.constants;
  for (auto& [name, value] : out) value = settings.number(name, value, "a constant of the application, by its name");
  const nlohmann::json given = settings.value("constants", "map", "the application's constants by name");
  if (given.is_null()) return out;
  if (!given.is_object())
    throw SettingError(settings.part(), "constants", "constants: expected a map of names to numbers");
  for (const auto& [name, value] : given.items()) {
    if (!app.constants.contains(name))
      throw SettingError(settings.part(), "constants",
                         fmt::format("constants: the application {} has no constant '{}'", app.name, name));
    if (!value.is_number())
      throw SettingError(settings.part(), "constants", "constants: " + name + ": expected a number");
    out[name] = value.get<double>();
  }
  return out;
}

std::string type_named(std::string_view key) {
  if (key == "guard") return std::string{kGuardType};
  if (key == "delivery") return std::string{kDeliveryType};
  return std::string{key};
}

}  // namespace mba::app
