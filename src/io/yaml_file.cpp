#include "io/yaml_file.hpp"

#include "io/nearest_name.hpp"
#include "io/text_file.hpp"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

namespace mba {

YamlFile::YamlFile(std::filesystem::path file) : YamlFile(file, read_text_file(file)) {}

namespace {

// Far more than any of MBA's files holds (a scenario of 10,000 requests is
// about 100,000), far less than YAML's aliases can make a few hundred bytes
// stand for ("billion laughs"): every reader may walk the whole tree.
constexpr std::size_t kMaxNodes = 2'000'000;
constexpr int kMaxDepth = 200;

// Walks the tree as its readers will, aliases expanded, counting its
// nodes and refusing a key given twice in one mapping (YAML forbids it;
// yaml-cpp would keep one of them without a word).
class TreeCheck {
 public:
  explicit TreeCheck(const YamlFile& file) : file_(file) {}

  void walk(const YAML::Node& node, int depth) {
    if (++nodes_ > kMaxNodes)
      file_.fail(node, fmt::format("more than {} values, aliases expanded (aliases that stand for more than they "
                                   "show?)",
                                   kMaxNodes));
    if (depth > kMaxDepth) file_.fail(node, fmt::format("nested deeper than {} levels", kMaxDepth));
    if (node.IsSequence()) {
      for (const auto& e : node) walk(e, depth + 1);
    } else if (node.IsMap()) {
      std::map<std::string, YAML::Mark> keys;
      for (const auto& e : node) {
        if (e.first.IsScalar()) {
          const auto [it, fresh] = keys.try_emplace(e.first.Scalar(), e.first.Mark());
          if (!fresh)
            file_.fail(e.first, fmt::format("key '{}' is given twice in this mapping (first at line {})",
                                            e.first.Scalar(), it->second.line + 1));
        }
        walk(e.first, depth + 1);
        walk(e.second, depth + 1);
      }
    }
  }

 private:
  const YamlFile& file_;
  std::size_t nodes_ = 0;
};

// Finds where a second document starts, reading no further than its first
// event: yaml-cpp's LoadAll never ends on some malformed input (it keeps
// finding one more empty document), so documents are counted one at a time.
class SecondDocument : public YAML::EventHandler {
 public:
  static std::optional<YAML::Mark> find(const std::string& text) {
    std::istringstream in(text);
    YAML::Parser parser(in);
    SecondDocument ignore;
    if (!parser.HandleNextDocument(ignore)) return std::nullopt;
    SecondDocument second;
    if (!parser.HandleNextDocument(second)) return std::nullopt;
    return second.start_;
  }

  void OnDocumentStart(const YAML::Mark& mark) override { start_ = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

 private:
  YAML::Mark start_ = YAML::Mark::null_mark();
};

}  // namespace

YamlFile::YamlFile(std::filesystem::path file, std::string_view text) : path_(std::move(file)) {
  const std::string content{text};
  std::optional<YAML::Mark> second;
  try {
    root_ = YAML::Load(content);
    second = SecondDocument::find(content);
  } catch (const YAML::ParserException& e) {
    throw FileError(path_, e.mark.line + 1, e.mark.column + 1, fmt::format("not valid YAML: {}", e.msg));
  }
  if (second) {
    const std::string message = "a second YAML document ('---', or text after the first one ends): a file holds one";
    if (second->is_null()) throw FileError(path_, message);
    throw FileError(path_, second->line + 1, second->column + 1, message);
  }
  TreeCheck{*this}.walk(root_, 0);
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
      fail(entry.first,
           fmt::format("{}: unknown key '{}'{} (expected one of: {})", where, key, did_you_mean(key, known), list));
    }
  }
}

}  // namespace mba
