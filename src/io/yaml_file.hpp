#pragma once

#include <yaml-cpp/yaml.h>

#include <fmt/format.h>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "io/file_error.hpp"

namespace mba {

// A YAML input file, read with errors that name the file, the line and what
// was expected: "maps/office.yaml:3:13: resolution: expected a positive
// number, got 'abc'".
class YamlFile {
 public:
  // Throws FileError when the file is missing or is not YAML.
  explicit YamlFile(std::filesystem::path file);
  // `text` read as if it were `file` (a file built into the program).
  YamlFile(std::filesystem::path file, std::string_view text);

  [[nodiscard]] const YAML::Node& root() const { return root_; }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  // A path written in this file, relative to the file's folder.
  [[nodiscard]] std::filesystem::path resolve(const std::filesystem::path& relative) const;

  [[noreturn]] void fail(const YAML::Node& at, const std::string& message) const;

  // The root (or `map`) must be a mapping; throws otherwise.
  void require_map(const YAML::Node& map, std::string_view what) const;
  // Throws for the first key of `map` not in `known`.
  void reject_unknown_keys(const YAML::Node& map, std::initializer_list<std::string_view> known,
                           std::string_view where) const;
  void reject_unknown_keys(const YAML::Node& map, const std::vector<std::string>& known, std::string_view where) const;

  // A required field of `map`, converted to T; `expected` says what it
  // should be ("a positive number").
  template <class T>
  [[nodiscard]] T get(const YAML::Node& map, std::string_view key, std::string_view expected) const {
    const YAML::Node node = map[std::string{key}];
    if (!node) fail(map, fmt::format("missing field '{}' ({})", key, expected));
    return as<T>(node, key, expected);
  }

  template <class T>
  [[nodiscard]] T get_or(const YAML::Node& map, std::string_view key, T fallback, std::string_view expected) const {
    const YAML::Node node = map[std::string{key}];
    if (!node) return fallback;
    return as<T>(node, key, expected);
  }

  // A number is finite: NaN and infinity (.nan, .inf) are no value any
  // setting takes, and would come out far from where they were written.
  template <class T>
  [[nodiscard]] T as(const YAML::Node& node, std::string_view what, std::string_view expected) const {
    if (!node.IsScalar()) fail(node, fmt::format("{}: expected {}", what, expected));
    try {
      T value = node.as<T>();
      if constexpr (std::is_floating_point_v<T>) {
        if (!std::isfinite(value)) throw YAML::Exception(node.Mark(), "not finite");
      }
      return value;
    } catch (const YAML::Exception&) {
      fail(node, fmt::format("{}: expected {}, got '{}'", what, expected, node.Scalar()));
    }
  }

 private:
  std::filesystem::path path_;
  YAML::Node root_;
};

}  // namespace mba
