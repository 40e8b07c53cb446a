#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/text_file.hpp"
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
  EXPECT_EQ(error_of([&] {
              file.reject_unknown_keys(file.root(), {"a", "resolutions"}, "test file");
            }),
            path.string() +
                ":2:1: test file: unknown key 'resolution', did you mean 'resolutions'? (expected one of: a, "
                "resolutions)");
}

TEST(YamlFile, RefusesMissingFilesAndBadSyntax) {
  EXPECT_EQ(error_of([] { YamlFile{"/nonexistent/x.yaml"}; }), "/nonexistent/x.yaml: cannot open the file");
  const auto path = write("syntax.yaml", "a: [1, 2\nb: 3\n");
  EXPECT_NE(error_of([&] { YamlFile{path}; }).find(path.string() + ":"), std::string::npos);
  EXPECT_NE(error_of([&] { YamlFile{path}; }).find("not valid YAML"), std::string::npos);
}

TEST(YamlFile, RefusesAKeyGivenTwiceASecondDocumentAndAliasesThatExpandWithoutEnd) {
  const auto twice = write("twice.yaml", "a: 1\nb:\n  c: 2\n  c: 3\n");
  EXPECT_EQ(error_of([&] { YamlFile{twice}; }),
            twice.string() + ":4:3: key 'c' is given twice in this mapping (first at line 3)");
  const auto two = write("two.yaml", "a: 1\n---\na: 2\n");
  EXPECT_NE(error_of([&] { YamlFile{two}; }).find(two.string() + ":2:1: a second YAML document"), std::string::npos);
  // yaml-cpp's LoadAll finds one more empty document after this one forever.
  const auto stray = write("stray.yaml", ", 4, 1]]\nboxes: [[0, 0, 2, 0.5]]\n");
  EXPECT_NE(error_of([&] { YamlFile{stray}; }).find("a second YAML document"), std::string::npos);
  // "Billion laughs": 9 levels of 9 aliases each, 387 million values in 300 bytes.
  std::string bomb = "l0: &l0 [x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 9; ++i) {
    bomb += fmt::format("l{}: &l{} [", i, i);
    for (int k = 0; k < 9; ++k) bomb += fmt::format("{}*l{}", k == 0 ? "" : ", ", i - 1);
    bomb += "]\n";
  }
  const auto laughs = write("laughs.yaml", bomb);
  EXPECT_NE(error_of([&] { YamlFile{laughs}; }).find("more than 2000000 values, aliases expanded"), std::string::npos);
  // Aliases that stand for little are YAML as usual.
  const YamlFile shared{write("shared.yaml", "a: &a {x: 1}\nb: *a\n")};
  EXPECT_EQ(shared.get<int>(shared.root()["b"], "x", "a number"), 1);
}

TEST(TextFile, ReadsOnlyRegularFilesAndNoMoreThanItsLimit) {
  EXPECT_EQ(error_of([] { (void)read_text_file("/dev/zero"); }),
            "/dev/zero: not a regular file (a device or a pipe): MBA reads inputs from files only");
  EXPECT_EQ(error_of([] { (void)read_text_file(folder().path()); }),
            folder().path().string() + ": a folder, where a file was expected");
  const auto eleven = write("eleven.txt", "0123456789\n");
  EXPECT_EQ(read_text_file(eleven, 11), "0123456789\n");
  EXPECT_EQ(error_of([&] { (void)read_text_file(eleven, 10); }),
            eleven.string() + ": larger than 10 bytes: not an input MBA reads");
  EXPECT_EQ(error_of([] { YamlFile{"/dev/zero"}; }),
            "/dev/zero: not a regular file (a device or a pipe): MBA reads inputs from files only");
}

TEST(YamlFile, ResolvesPathsRelativeToItsFolder) {
  const YamlFile file{write("rel.yaml", "x: 1\n")};
  EXPECT_EQ(file.resolve("maps/office.yaml"), folder() / "maps/office.yaml");
  EXPECT_EQ(file.resolve("/abs/office.yaml"), std::filesystem::path{"/abs/office.yaml"});
}

}  // namespace
}  // namespace mba
