#include "core/settings.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <limits>
#include <numeric>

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

namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::optional<std::string> nearest_name(std::string_view name, const std::vector<std::string>& known) {
  std::optional<std::string> best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const auto& k : known) {
    const std::size_t d = edit_distance(name, k);
    if (d < best_distance) {
      best_distance = d;
      best = k;
    }
  }
  if (!best || best_distance * 3 > std::max(name.size(), best->size())) return std::nullopt;
  return best;
}

std::string did_you_mean(std::string_view name, const std::vector<std::string>& known) {
  const auto near = nearest_name(name, known);
  return near ? fmt::format(", did you mean '{}'?", *near) : std::string{};
}

}  // namespace mba
