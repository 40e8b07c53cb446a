#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/yaml_file.hpp"
#include "temp_dir.hpp"

namespace mba {
namespace {

// Files of this process's own: ctest runs the tests in parallel processes.
const test::TempDir& folder() {
  static const test::TempDir dir{"mba-io-test"};
  return dir;
}

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto path = folder() / name;
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const FileError& e) {
    return e.what();
  }
  return "no error";
}

TEST(YamlFile, ReadsTypedFieldsWithDefaults) {
  const YamlFile file{write("ok.yaml", "a: 1.5\nb: text\n")};
  EXPECT_DOUBLE_EQ(file.get<double>(file.root(), "a", "a number"), 1.5);
  EXPECT_EQ(file.get<std::string>(file.root(), "b", "text"), "text");
  EXPECT_EQ(file.get_or<int>(file.root(), "c", 7, "a number"), 7);
}

TEST(YamlFile, ErrorsNameTheFileTheLineAndWhatWasExpected) {
  const auto path = write("bad.yaml", "a: 1\nresolution: abc\n");
  const YamlFile file{path};
  EXPECT_EQ(error_of([&] { (void)file.get<double>(file.root(), "resolution", "a positive number"); }),
            path.string() + ":2:13: resolution: expected a positive number, got 'abc'");
  EXPECT_EQ(error_of([&] { (void)file.get<double>(file.root(), "missing", "a number"); }),
            path.string() + ":1:1: missing field 'missing' (a number)");
  EXPECT_EQ(error_of([&] { file.reject_unknown_keys(file.root(), {"a"}, "test file"); }),
            path.string() + ":2:1: test file: unknown key 'resolution' (expected one of: a)");
}

TEST(YamlFile, RefusesMissingFilesAndBadSyntax) {
  EXPECT_EQ(error_of([] { YamlFile{"/nonexistent/x.yaml"}; }), "/nonexistent/x.yaml: cannot open the file");
  const auto path = write("syntax.yaml", "a: [1, 2\nb: 3\n");
  EXPECT_NE(error_of([&] { YamlFile{path}; }).find(path.string() + ":"), std::string::npos);
  EXPECT_NE(error_of([&] { YamlFile{path}; }).find("not valid YAML"), std::string::npos);
}

TEST(YamlFile, ResolvesPathsRelativeToItsFolder) {
  const YamlFile file{write("rel.yaml", "x: 1\n")};
  EXPECT_EQ(file.resolve("maps/office.yaml"), folder() / "maps/office.yaml");
  EXPECT_EQ(file.resolve("/abs/office.yaml"), std::filesystem::path{"/abs/office.yaml"});
}

}  // namespace
}  // namespace mba
