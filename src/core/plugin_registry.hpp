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

namespace mba {

// A plug-in's settings, as the scenario file gives them (a JSON object).
using PluginConfig = nlohmann::json;

// Factories of one kind of plug-in (behaviors, motivations ...) by name, so
// that a user adds one by writing a class and registering it, without
// touching the core. One registry per run; never global.
template <class Interface, class Meta = std::monostate>
class PluginRegistry {
 public:
  using Factory = std::function<std::unique_ptr<Interface>(const PluginConfig&)>;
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

  // Registers T, built from the plug-in's settings if it takes them.
  template <std::derived_from<Interface> T>
  void add(std::string name, Meta meta = {}, std::string description = {}) {
    add(
        std::move(name),
        [](const PluginConfig& config) -> std::unique_ptr<Interface> {
          if constexpr (std::constructible_from<T, const PluginConfig&>) {
            return std::make_unique<T>(config);
          } else {
            (void)config;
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

  // No settings (null) reach the factory as an empty object.
  [[nodiscard]] std::unique_ptr<Interface> create(std::string_view name, const PluginConfig& config = {}) const {
    return at(name).factory(config.is_null() ? PluginConfig::object() : config);
  }

  [[nodiscard]] const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::vector<Entry> entries_;
};

}  // namespace mba
