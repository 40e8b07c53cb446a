#include "core/settings.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <limits>
#include <numeric>

#include "io/nearest_name.hpp"

namespace mba {

Settings::Settings(std::string part, nlohmann::json given, nlohmann::json offered)
    : part_(std::move(part)),
      given_(given.is_null() ? nlohmann::json::object() : std::move(given)),
      offered_(offered.is_null() ? nlohmann::json::object() : std::move(offered)) {
  if (!given_.is_object() || !offered_.is_object())
    throw SettingError(part_, "", fmt::format("{}: expected its settings as a map of names to values", part_));
}

const nlohmann::json* Settings::declare(std::string_view name, std::string_view kind, nlohmann::json fallback,
                                        std::string_view help) {
  // A part may read a setting twice (a shared helper); it is declared once.
  if (names_.insert(std::string{name}).second)
    declared_.push_back({std::string{name}, std::string{kind}, std::move(fallback), std::string{help}});
  if (const auto it = given_.find(name); it != given_.end()) return &*it;
  if (const auto it = offered_.find(name); it != offered_.end()) return &*it;
  return nullptr;
}

void Settings::wrong_kind(std::string_view name, std::string_view kind, const nlohmann::json& got) const {
  throw SettingError(part_, std::string{name},
                     fmt::format("{}: setting '{}': expected {}, got {}", part_, name, kind, got.dump()));
}

template <class T, class Fits>
T Settings::read(std::string_view name, std::string_view kind, std::string_view expected, T fallback,
                 std::string_view help, Fits fits) {
  const nlohmann::json* v = declare(name, kind, fallback, help);
  if (v == nullptr) return fallback;
  if (!fits(*v)) wrong_kind(name, expected, *v);
  return v->get<T>();
}

double Settings::number(std::string_view name, double fallback, std::string_view help) {
  return read(name, "number", "a number", fallback, help, [](const nlohmann::json& v) { return v.is_number(); });
}

double Settings::number(std::string_view name, double fallback, Range range, std::string_view help) {
  const std::string kind = fmt::format("number from {:g} to {:g}", range.min, range.max);
  return read(name, kind, "a " + kind, fallback, help, [&](const nlohmann::json& v) {
    return v.is_number() && v.get<double>() >= range.min && v.get<double>() <= range.max;
  });
}

std::int64_t Settings::whole(std::string_view name, std::int64_t fallback, std::string_view help) {
  return read(name, "whole number", "a whole number", fallback, help,
              [](const nlohmann::json& v) { return v.is_number_integer(); });
}

std::uint64_t Settings::natural(std::string_view name, std::uint64_t fallback, std::string_view help) {
  return read(name, "whole number", "a whole number from 0", fallback, help, [](const nlohmann::json& v) {
    return v.is_number_unsigned() || (v.is_number_integer() && v.get<std::int64_t>() >= 0);
  });
}

bool Settings::flag(std::string_view name, bool fallback, std::string_view help) {
  return read(name, "true or false", "true or false", fallback, help,
              [](const nlohmann::json& v) { return v.is_boolean(); });
}

std::string Settings::text(std::string_view name, std::string fallback, std::string_view help) {
  return read(name, "text", "text", std::move(fallback), help, [](const nlohmann::json& v) { return v.is_string(); });
}

std::optional<double> Settings::optional_number(std::string_view name, Range range, std::string_view help) {
  const std::string kind = fmt::format("number from {:g} to {:g}", range.min, range.max);
  const nlohmann::json* v = declare(name, kind, nullptr, help);
  if (v == nullptr) return std::nullopt;
  if (!v->is_number() || !(v->get<double>() >= range.min && v->get<double>() <= range.max))
    wrong_kind(name, "a " + kind, *v);
  return v->get<double>();
}

nlohmann::json Settings::value(std::string_view name, std::string_view kind, std::string_view help) {
  const nlohmann::json* v = declare(name, kind, nullptr, help);
  return v == nullptr ? nlohmann::json{} : *v;
}

void Settings::check() const {
  std::vector<std::string> known(names_.begin(), names_.end());
  for (const auto& [key, value] : given_.items()) {
    if (names_.contains(key)) continue;
    throw SettingError(
        part_, key,
        fmt::format("{}: unknown setting '{}'{} (its settings: {})", part_, key, did_you_mean(key, known),
                    known.empty() ? "none" : fmt::format("{}", fmt::join(known, ", "))));
  }
}

}  // namespace mba
