#include "application/application.hpp"

#include <algorithm>
#include <stdexcept>

namespace mba::app {

bool is_framework_param(std::string_view name) { return name == "stage" || name == "request" || name == "priority"; }

const Stage* TaskType::stage(std::string_view name) const {
  const auto it = std::ranges::find(recipe, name, &Stage::name);
  return it == recipe.end() ? nullptr : &*it;
}

const ActionMeaning* PlanningModel::meaning_of(std::string_view action) const {
  const auto it = std::ranges::find(actions, action, &ActionMeaning::action);
  return it == actions.end() ? nullptr : &*it;
}

const TaskType* Application::find(std::string_view type) const {
  const auto it = std::ranges::find(types, type, [](const TaskType& t) { return t.info.name; });
  return it == types.end() ? nullptr : &*it;
}

std::map<std::string, double, std::less<>> constants_with(const Application& app, const nlohmann::json& settings) {
  auto out = app.constants;
  const auto number = [](const std::string& name, const nlohmann::json& v) {
    if (!v.is_number()) throw std::invalid_argument(name + ": expected a number");
    return v.get<double>();
  };
  for (auto& [name, value] : out)
    if (settings.contains(name)) value = number(name, settings.at(name));
  if (settings.contains("constants"))
    for (const auto& [name, value] : settings.at("constants").items()) out[name] = number(name, value);
  return out;
}

std::string type_named(std::string_view key) {
  if (key == "guard") return "Guard";
  if (key == "delivery") return "Deliver-Message";
  return std::string{key};
}

}  // namespace mba::app
