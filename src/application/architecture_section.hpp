#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace YAML {
class Node;
}

namespace mba {
class YamlFile;
}

namespace mba::app {

// Where a file says something, kept for errors found only after the file
// is read: whether a part's name is known is checked when a run makes its
// parts (a program may register its own).
struct FilePlace {
  std::filesystem::path file;
  int line = 0;
  int column = 0;
};

// A file's `architecture:` section, an application's or a scenario's:
// which motivations and behaviors the robot has, the subsumption order,
// SNOW's bindings. What it does not give is what lies under it (the
// paper's robot under an application, the application's under a scenario);
// docs/APPLICATIONS.md and docs/SCENARIOS.md.
struct ArchitectureSection {
  template <class T>
  struct Given {
    T value;
    FilePlace at;
  };
  using Names = std::vector<std::string>;
  using Bindings = std::vector<std::pair<std::string, std::string>>;  // task type, behavior

  std::optional<Given<Names>> motivations;
  std::optional<Given<Names>> behaviors;
  std::optional<Given<Names>> order;
  std::optional<Given<Bindings>> snow;
};

// Reads `node` (a map of motivations, behaviors, order and snow): each list
// of distinct names, not empty. Throws FileError at the line of what is wrong.
[[nodiscard]] ArchitectureSection read_architecture_section(const YamlFile& file, const YAML::Node& node);

// A list of part names: a sequence of distinct names, not empty.
[[nodiscard]] std::vector<std::string> part_names(const YamlFile& file, const YAML::Node& node,
                                                  const std::string& what);

// Where `node` is in `file`.
[[nodiscard]] FilePlace place_of(const YamlFile& file, const YAML::Node& node);

}  // namespace mba::app
