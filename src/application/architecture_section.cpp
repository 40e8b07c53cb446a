#include "application/architecture_section.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "io/yaml_file.hpp"

namespace mba::app {

FilePlace place_of(const YamlFile& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return {file.path(), 0, 0};
  return {file.path(), mark.line + 1, mark.column + 1};
}

std::vector<std::string> part_names(const YamlFile& file, const YAML::Node& node, const std::string& what) {
  if (!node.IsSequence() || node.size() == 0) file.fail(node, what + ": expected a list of names, [A, B, ...]");
  std::vector<std::string> out;
  for (const auto& item : node) {
    const auto name = file.as<std::string>(item, what, "a name");
    if (std::ranges::find(out, name) != out.end()) file.fail(item, fmt::format("{}: '{}' twice", what, name));
    out.push_back(name);
  }
  return out;
}

ArchitectureSection read_architecture_section(const YamlFile& file, const YAML::Node& node) {
  file.require_map(node, "architecture");
  file.reject_unknown_keys(node, {"motivations", "behaviors", "order", "snow"}, "architecture");
  ArchitectureSection section;
  const auto names = [&](const char* key) -> std::optional<ArchitectureSection::Given<ArchitectureSection::Names>> {
    if (!node[key]) return std::nullopt;
    return ArchitectureSection::Given<ArchitectureSection::Names>{
        part_names(file, node[key], fmt::format("architecture {}", key)), place_of(file, node[key])};
  };
  section.motivations = names("motivations");
  section.behaviors = names("behaviors");
  section.order = names("order");
  if (const YAML::Node snow = node["snow"]) {
    file.require_map(snow, "architecture snow");
    ArchitectureSection::Bindings bindings;
    for (const auto& binding : snow)
      bindings.emplace_back(binding.first.Scalar(),
                            file.as<std::string>(binding.second, binding.first.Scalar(), "a behavior's name"));
    section.snow = ArchitectureSection::Given<ArchitectureSection::Bindings>{std::move(bindings), place_of(file, snow)};
  }
  return section;
}

}  // namespace mba::app
