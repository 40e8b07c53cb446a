#include "io/yaml_file.hpp"

#include "io/text_file.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace mba {

YamlFile::YamlFile(std::filesystem::path file) : YamlFile(file, read_text_file(file)) {}

YamlFile::YamlFile(std::filesystem::path file, std::string_view text) : path_(std::move(file)) {
  try {
    root_ = YAML::Load(std::string{text});
  } catch (const YAML::ParserException& e) {
    throw FileError(path_, e.mark.line + 1, e.mark.column + 1, fmt::format("not valid YAML: {}", e.msg));
  }
}

std::filesystem::path YamlFile::resolve(const std::filesystem::path& relative) const {
  if (relative.is_absolute()) return relative;
  return (path_.parent_path() / relative).lexically_normal();
}

void YamlFile::fail(const YAML::Node& at, const std::string& message) const {
  const YAML::Mark mark = at.Mark();
  if (mark.is_null()) throw FileError(path_, message);
  throw FileError(path_, mark.line + 1, mark.column + 1, message);
}

void YamlFile::require_map(const YAML::Node& map, std::string_view what) const {
  if (!map.IsMap()) fail(map, fmt::format("{}: expected a mapping of keys to values", what));
}

void YamlFile::reject_unknown_keys(const YAML::Node& map, std::initializer_list<std::string_view> known,
                                   std::string_view where) const {
  reject_unknown_keys(map, std::vector<std::string>(known.begin(), known.end()), where);
}

void YamlFile::reject_unknown_keys(const YAML::Node& map, const std::vector<std::string>& known,
                                   std::string_view where) const {
  for (const auto& entry : map) {
    const std::string key = entry.first.Scalar();
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      fail(entry.first, fmt::format("{}: unknown key '{}' (expected one of: {})", where, key, list));
    }
  }
}

}  // namespace mba
