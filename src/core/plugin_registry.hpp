#pragma once

#include <fmt/format.h>
#include <concepts>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/settings.hpp"

namespace mba {

// A plug-in's settings, as the scenario file gives them (a JSON object).
using PluginConfig = nlohmann::json;

// Factories of one kind of plug-in (behaviors, motivations ...) by name, so
// that a user adds one by writing a class and registering it, without
// touching the core. One registry per run; never global. A plug-in reads
// its settings through Settings, declaring each as it reads it; whatever
// the file gives that it did not declare is refused once it is made.
template <class Interface, class Meta = std::monostate>
class PluginRegistry {
 public:
  using Factory = std::function<std::unique_ptr<Interface>(Settings&)>;
  struct Entry {
    std::string name;
    Meta meta;
    std::string description;
    Factory factory;
  };

  // Throws std::invalid_argument on a duplicate name.
  void add(std::string name, Factory factory, Meta meta = {}, std::string description = {}) {
    if (find(name) != nullptr) throw std::invalid_argument(fmt::format("'{}' is already registered", name));
    entries_.push_back({std::move(name), std::move(meta), std::move(description), std::move(factory)});
  }

  // Registers T, built from the plug-in's settings if it takes them (a
  // plug-in without settings refuses any).
  template <std::derived_from<Interface> T>
  void add(std::string name, Meta meta = {}, std::string description = {}) {
    add(
        std::move(name),
        [](Settings& settings) -> std::unique_ptr<Interface> {
          if constexpr (std::constructible_from<T, Settings&>) {
            return std::make_unique<T>(settings);
          } else {
            (void)settings;
            return std::make_unique<T>();
          }
        },
        std::move(meta), std::move(description));
  }

  [[nodiscard]] const Entry* find(std::string_view name) const {
    for (const auto& e : entries_) {
      if (e.name == name) return &e;
    }
    return nullptr;
  }

  // Throws std::out_of_range naming the known plug-ins.
  [[nodiscard]] const Entry& at(std::string_view name) const {
    if (const Entry* e = find(name)) return *e;
    std::string known;
    for (const auto& e : entries_) known += (known.empty() ? "" : ", ") + e.name;
    throw std::out_of_range(fmt::format("unknown plug-in '{}' (known: {})", name, known.empty() ? "none" : known));
  }

  // The plug-in made with `config` (null: no settings) and what the run
  // offers every plug-in (`offered`, such as its seed: taken or left).
  // Throws SettingError for a setting of the wrong kind or one it does not
  // declare.
  [[nodiscard]] std::unique_ptr<Interface> create(std::string_view name, const PluginConfig& config = {},
                                                  const PluginConfig& offered = {}) const {
    const Entry& entry = at(name);
    Settings settings{entry.name, config, offered};
    auto made = entry.factory(settings);
    settings.check();
    return made;
  }

  // What the plug-in declares, read off one made with no settings.
  [[nodiscard]] std::vector<SettingDeclaration> settings_of(std::string_view name) const {
    const Entry& entry = at(name);
    Settings settings{entry.name, PluginConfig::object()};
    (void)entry.factory(settings);
    return settings.declared();
  }

  [[nodiscard]] const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::vector<Entry> entries_;
};

}  // namespace mba
