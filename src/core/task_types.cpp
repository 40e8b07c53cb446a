#include "core/task_types.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <stdexcept>

namespace mba {

void TaskTypeRegistry::add(TaskTypeInfo info) {
  for (const auto& t : types_) {
    if (t.name == info.name)
      throw std::invalid_argument(fmt::format("task type '{}' is already registered", info.name));
    if (t.letter == info.letter) {
      throw std::invalid_argument(
          fmt::format("task type '{}': letter '{}' is already used by '{}'", info.name, info.letter, t.name));
    }
  }
  types_.push_back(std::move(info));
}

const TaskTypeInfo* TaskTypeRegistry::find(std::string_view name) const {
  const auto it = std::find_if(types_.begin(), types_.end(), [&](const TaskTypeInfo& t) { return t.name == name; });
  return it == types_.end() ? nullptr : &*it;
}

const TaskTypeInfo& TaskTypeRegistry::at(std::string_view name) const {
  if (const auto* t = find(name)) return *t;
  std::string known;
  for (const auto& t : types_) known += (known.empty() ? "" : ", ") + t.name;
  throw std::out_of_range(fmt::format("unknown task type '{}' (known: {})", name, known.empty() ? "none" : known));
}

std::optional<std::string> TaskTypeRegistry::check(std::string_view type, const Parameters& params) const {
  const TaskTypeInfo* info = find(type);
  if (info == nullptr) return fmt::format("unknown task type '{}'", type);
  for (const auto& spec : info->params) {
    const ParamValue* value = params.find(spec.name);
    if (value == nullptr) {
      if (spec.required) return fmt::format("{}: missing parameter '{}' ({})", type, spec.name, to_string(spec.kind));
      continue;
    }
    if (kind_of(*value) != spec.kind) {
      return fmt::format("{}: parameter '{}' must be a {}, not a {}", type, spec.name, to_string(spec.kind),
                         to_string(kind_of(*value)));
    }
  }
  for (const auto& entry : params) {
    const std::string& name = entry.first;  // not a structured binding: clang 14 cannot capture those
    const bool declared =
        std::any_of(info->params.begin(), info->params.end(), [&](const ParamSpec& s) { return s.name == name; });
    if (!declared) return fmt::format("{}: unknown parameter '{}'", type, name);
  }
  return std::nullopt;
}

}  // namespace mba
