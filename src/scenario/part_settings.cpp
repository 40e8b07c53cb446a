#include "scenario/part_settings.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <optional>

#include "behaviors/standard_behaviors.hpp"
#include "io/file_error.hpp"
#include "io/nearest_name.hpp"
#include "motivations/standard_motivations.hpp"
#include "scenario/run_world.hpp"

namespace mba {

namespace {

const ScenarioSpec::Place* place_of(const ScenarioSpec& spec, const std::string& name) {
  const auto it = spec.setting_places.find(name);
  return it == spec.setting_places.end() ? nullptr : &it->second;
}

std::optional<std::string> first_unknown(const std::vector<std::string>& names, const std::vector<std::string>& known) {
  for (const auto& name : names)
    if (std::ranges::find(known, name) == known.end()) return name;
  return std::nullopt;
}

[[noreturn]] void fail_at(const ScenarioSpec& spec, const ScenarioSpec::Place* at, const std::string& message) {
  if (at == nullptr) throw FileError(spec.file, message);
  throw FileError(at->file.empty() ? spec.file : at->file, at->line, at->column, message);
}

}  // namespace

void fail_at_setting(const ScenarioSpec& spec, std::string_view section, const SettingError& refused) {
  const std::string part = fmt::format("{}.{}", section, refused.part());
  const ScenarioSpec::Place* at = place_of(spec, part + "." + refused.key());
  std::string_view where = section;
  // The Plan motivation's settings are the scenario's `planner` section too.
  if (at == nullptr && refused.part() == kPlannerPart) {
    at = place_of(spec, "planner." + refused.key());
    if (at != nullptr) where = "planner";
  }
  if (at == nullptr) at = place_of(spec, part);
  fail_at(spec, at, fmt::format("{}: {}", where, refused.what()));
}

void check_part_names(const ScenarioSpec& spec, std::string_view section, const nlohmann::json& given,
                      const std::vector<std::string>& known, std::initializer_list<std::string_view> also) {
  if (!given.is_object()) return;
  std::vector<std::string> names = known;
  for (const auto a : also) names.emplace_back(a);
  std::vector<std::string> parts;
  for (const auto& [name, settings] : given.items()) parts.push_back(name);
  if (const auto name = first_unknown(parts, names))
    fail_at(spec, place_of(spec, fmt::format("{}.{}", section, *name)),
            fmt::format("{}: unknown part '{}'{} (expected one of: {})", section, *name, did_you_mean(*name, names),
                        fmt::join(names, ", ")));
}

namespace {

template <class Registry>
std::vector<std::string> names_of(const Registry& registry) {
  std::vector<std::string> out;
  for (const auto& entry : registry.entries()) out.push_back(entry.name);
  return out;
}

void check_listed(const ScenarioSpec& spec, const std::string& where, const std::vector<std::string>& listed,
                  const std::vector<std::string>& known, std::string_view what) {
  if (const auto name = first_unknown(listed, known))
    fail_at(spec, place_of(spec, where),
            fmt::format("{}: no {} '{}'{} (known: {})", where, what, *name, did_you_mean(*name, known),
                        fmt::join(known, ", ")));
}

}  // namespace

void check_architecture(const ScenarioSpec& spec, const BehaviorRegistry& behaviors,
                        const MotivationRegistry& motivations) {
  const ArchitectureSpec& a = spec.architecture;
  check_listed(spec, "architecture.motivations", a.motivations, names_of(motivations), "motivation");
  check_listed(spec, "architecture.behaviors", a.behaviors, names_of(behaviors), "behavior");
  check_listed(spec, "architecture.order", a.order, a.behaviors, "behavior of the architecture");
  std::vector<std::string> bound;
  for (const auto& [type, behavior] : a.snow) bound.push_back(behavior);
  check_listed(spec, "architecture.snow", bound, a.behaviors, "behavior of the architecture");
  // The planner section is Plan's settings: without Plan, nothing would read them.
  const bool has_plan = std::ranges::find(a.motivations, kPlannerPart) != a.motivations.end();
  if (const auto* planner = place_of(spec, "planner"); planner != nullptr && !has_plan)
    fail_at(spec, planner, "planner: the architecture has no Plan motivation to take these settings");
  check_part_names(spec, "motivations", spec.motivations, a.motivations);
  check_part_names(spec, "behaviors", spec.behaviors, a.behaviors);
}

std::vector<PartSettings> declared_settings(const ScenarioSpec& spec) {
  RunWorld world{spec};
  std::vector<PartSettings> out;
  MotivationRegistry motivations;
  register_standard_motivations(motivations, world.model, {}, {}, nullptr);
  for (const auto& entry : motivations.entries())
    out.push_back({"motivations", entry.name, entry.description, motivations.settings_of(entry.name)});
  BehaviorRegistry behaviors;
  behaviors::register_standard_behaviors(behaviors, world.places.map.grid);
  for (const auto& entry : behaviors.entries())
    out.push_back({"behaviors", entry.name, entry.description, behaviors.settings_of(entry.name)});
  return out;
}

std::string settings_markdown(const std::vector<PartSettings>& parts) {
  std::string out;
  for (const auto& part : parts) {
    out += fmt::format("**{}** ({}: {}): {}\n\n", part.part, part.section, part.part, part.description);
    if (part.settings.empty()) {
      out += "No settings.\n\n";
      continue;
    }
    out += "| key | default | what |\n|---|---|---|\n";
    for (const auto& s : part.settings) {
      const std::string fallback = s.fallback.is_null() ? "—" : s.fallback.dump();
      out += fmt::format("| `{}` | {} | {} ({}) |\n", s.name, fallback, s.help, s.kind);
    }
    out += "\n";
  }
  return out;
}

}  // namespace mba
