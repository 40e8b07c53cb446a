#pragma once

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/behavior.hpp"
#include "core/motivation.hpp"
#include "core/settings.hpp"
#include "scenario/scenario_spec.hpp"

namespace mba {

// The scenario's parts made from their settings, with what a part refuses
// reported at the file's line: a misspelt setting under `behaviors:`,
// `motivations:` or `planner:` stops the run before it starts, as a bad
// key anywhere else in the file does.

// Throws FileError at the line of the setting `refused` names in `section`
// ("behaviors", "motivations"; Plan's settings may come from `planner`).
[[noreturn]] void fail_at_setting(const ScenarioSpec& spec, std::string_view section, const SettingError& refused);

// Throws FileError at the line of the first part `section` names that is
// not among `known` (nor `also`, such as `order`), with the nearest name.
void check_part_names(const ScenarioSpec& spec, std::string_view section, const nlohmann::json& given,
                      const std::vector<std::string>& known, std::initializer_list<std::string_view> also = {});

// Throws FileError at its line when the scenario's architecture names a
// part the registries lack, binds a task type to a behavior it does not
// list, or gives settings (`behaviors:`, `motivations:`) to a part it does
// not have.
void check_architecture(const ScenarioSpec& spec, const BehaviorRegistry& behaviors,
                        const MotivationRegistry& motivations);

// The settings a part declares, for `mba settings` and the docs.
struct PartSettings {
  std::string section;  // "motivations", "behaviors"
  std::string part;
  std::string description;
  std::vector<SettingDeclaration> settings;
};

// What every standard motivation and behavior declares, each made once
// with no settings in the scenario's world.
std::vector<PartSettings> declared_settings(const ScenarioSpec& spec);

// The declarations as Markdown tables, one per part (docs/SCENARIOS.md
// holds this text, and a test keeps it so).
std::string settings_markdown(const std::vector<PartSettings>& parts);

// `make()`, with a SettingError it throws reported at its line.
template <class Make>
auto make_part(const ScenarioSpec& spec, std::string_view section, Make make) {
  try {
    return make();
  } catch (const SettingError& refused) {
    fail_at_setting(spec, section, refused);
  }
}

}  // namespace mba
