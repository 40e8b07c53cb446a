#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace mba {

// One setting a part reads: its name, what kind of value, its default and
// one line of help. What `mba settings` lists and docs/SCENARIOS.md shows.
struct SettingDeclaration {
  std::string name;
  std::string kind;         // "number", "whole number", "true or false", "text", "map", "number or text"
  nlohmann::json fallback;  // null: none (the setting is optional)
  std::string help;
};

// A setting refused: given but declared by no one (a misspelling, most
// often), or of the wrong kind. Names the part and the key, so that
// whoever read the file can point at the line.
class SettingError : public std::invalid_argument {
 public:
  SettingError(std::string part, std::string key, const std::string& message)
      : std::invalid_argument(message), part_(std::move(part)), key_(std::move(key)) {}
  [[nodiscard]] const std::string& part() const { return part_; }
  [[nodiscard]] const std::string& key() const { return key_; }

 private:
  std::string part_;
  std::string key_;
};

// A part's settings, read through their declarations, as Nav2's nodes
// declare a parameter and read it in one call: the name, the default and the
// help are written once, where the value is used. Reading a setting of the
// wrong kind throws; once the part is made, check() refuses whatever was
// given and never declared, with the nearest declared name.
class Settings {
 public:
  // `part`: the name the file gives it ("Survive", "Goto"). `given` must be
  // a JSON object (or null: nothing given). `offered`: values the run offers
  // every part (its seed), which a part may read or leave; what is given wins.
  Settings(std::string part, nlohmann::json given, nlohmann::json offered = nullptr);

  double number(std::string_view name, double fallback, std::string_view help);
  // A number that must lie in [min, max]: the bounds are declared with it
  // (`mba settings` shows them) and a value outside is refused, so that
  // no period of 0, speed below 0 or limit of 1e308 gets into a part.
  struct Range {
    double min;
    double max;
  };
  double number(std::string_view name, double fallback, Range range, std::string_view help);
  std::int64_t whole(std::string_view name, std::int64_t fallback, std::string_view help);
  // A whole number from 0 up (a seed).
  std::uint64_t natural(std::string_view name, std::uint64_t fallback, std::string_view help);
  bool flag(std::string_view name, bool fallback, std::string_view help);
  std::string text(std::string_view name, std::string fallback, std::string_view help);
  // A number in [min, max] with no default: nothing when not given.
  std::optional<double> optional_number(std::string_view name, Range range, std::string_view help);
  // A setting the part reads itself (a map, or a value of several kinds):
  // null when not given.
  nlohmann::json value(std::string_view name, std::string_view kind, std::string_view help);

  // Throws SettingError for the first key given that nothing declared.
  void check() const;

  [[nodiscard]] const std::string& part() const { return part_; }
  [[nodiscard]] const std::vector<SettingDeclaration>& declared() const { return declared_; }

 private:
  const nlohmann::json* declare(std::string_view name, std::string_view kind, nlohmann::json fallback,
                                std::string_view help);
  [[noreturn]] void wrong_kind(std::string_view name, std::string_view kind, const nlohmann::json& got) const;
  // The setting declared, and its value (or `fallback`) once `fits` says it
  // is of its kind.
  template <class T, class Fits>
  T read(std::string_view name, std::string_view kind, std::string_view expected, T fallback, std::string_view help,
         Fits fits);

  std::string part_;
  nlohmann::json given_;
  nlohmann::json offered_;
  std::vector<SettingDeclaration> declared_;
  std::set<std::string, std::less<>> names_;
};

}  // namespace mba
