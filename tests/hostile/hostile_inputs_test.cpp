// The corpus of hostile inputs (tests/hostile/corpus/<family>/): files a
// user might write by mistake or an attacker on purpose. Each says, in its
// first lines, what it tries and the error it must give:
//   # hostile: a seed that is not a number
//   # expect: seed
//   # at line: 6          (or "-" where the error has no line)
// and each must be refused with an error that names the file (and the line)
// and says that: no crash, no hang, nothing accepted. Run under ASan and
// UBSan too (make asan).
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "application/application_file.hpp"
#include "io/file_error.hpp"
#include "nav/map_io.hpp"
#include "nav/waypoints.hpp"
#include "pddl/parser.hpp"
#include "pddl/syntax_error.hpp"
#include "scenario/scenario_file.hpp"
#include "scenario/scenario_runner.hpp"
#include "temp_dir.hpp"

namespace mba {
namespace {

const std::filesystem::path kCorpus = std::filesystem::path(MBA_SOURCE_DIR) / "tests/hostile/corpus";

struct Expectation {
  std::string what;
  std::string message;
  std::optional<int> line;
};

// The header every case begins with; a case without one is itself an error.
Expectation expectation_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  Expectation e;
  bool has_message = false;
  bool has_line = false;
  std::string text;
  for (int i = 0; i < 3 && std::getline(in, text); ++i) {
    const auto field = [&](const std::string& name) -> std::optional<std::string> {
      const auto at = text.find(name);
      if (at == std::string::npos || at > 2) return std::nullopt;
      return text.substr(at + name.size());
    };
    if (const auto v = field("hostile: ")) e.what = *v;
    if (const auto v = field("expect: ")) {
      e.message = *v;
      has_message = true;
    }
    if (const auto v = field("at line: ")) {
      has_line = true;
      if (*v != "-") e.line = std::stoi(*v);
    }
  }
  if (!has_message || !has_line || e.what.empty())
    ADD_FAILURE() << file << ": a case begins with '# hostile:', '# expect:' and '# at line:'";
  return e;
}

using Loader = std::function<void(const std::filesystem::path&)>;

const std::map<std::string, Loader>& loaders() {
  static const std::map<std::string, Loader> all{
      // As `mba run` reads it: some settings are checked by the parts that
      // read them, when the run is composed (a hostile case never runs).
      {"scenario",
       [](const auto& f) {
         const test::TempDir out{"mba-hostile"};
         (void)run_scenario(load_scenario(f), RunOptions{.out = out.path()});
       }},
      {"application", [](const auto& f) { (void)app::load_application(f); }},
      {"waypoints", [](const auto& f) { (void)nav::load_waypoints(f); }},
      {"map", [](const auto& f) { (void)nav::load_map(f); }},
      {"domain", [](const auto& f) { (void)pddl::load_domain(f); }},
      {"problem",
       [](const auto& f) { (void)pddl::load_problem(f, pddl::load_domain(kCorpus / "problem.domain.pddl")); }},
  };
  return all;
}

// What loading `file` threw: only MBA's two errors for bad input count.
std::string error_of(const Loader& load, const std::filesystem::path& file) {
  try {
    load(file);
  } catch (const FileError& e) {
    return e.what();
  } catch (const pddl::SyntaxError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string{"not a FileError or SyntaxError: "} + e.what();
  }
  return "accepted";
}

class HostileInputs : public ::testing::TestWithParam<std::string> {};

TEST_P(HostileInputs, EachIsRefusedWithTheErrorItMustGive) {
  const std::string family = GetParam();
  const Loader& load = loaders().at(family);
  int cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kCorpus / family)) {
    const std::filesystem::path file = entry.path();
    const Expectation expected = expectation_of(file);
    const std::string error = error_of(load, file);
    ++cases;
    const bool names_the_file = error.starts_with(file.string() + ":");
    const std::string at = expected.line ? fmt::format("{}:{}:", file.string(), *expected.line) : file.string();
    const bool names_the_line = error.starts_with(at);
    const bool says_it = error.find(expected.message) != std::string::npos;
    EXPECT_TRUE(names_the_file && names_the_line && says_it)
        << file.filename().string() << " (" << expected.what << "): expected an error at " << at << " saying '"
        << expected.message << "'\n  got: " << error;
  }
  EXPECT_GE(cases, 15) << "every family has its cases";
}

INSTANTIATE_TEST_SUITE_P(Corpus, HostileInputs,
                         ::testing::Values("scenario", "application", "waypoints", "map", "domain", "problem"),
                         [](const ::testing::TestParamInfo<std::string>& family) { return family.param; });

TEST(HostileCorpus, HoldsAtLeastTwoHundredCasesEachWithAFamily) {
  int cases = 0;
  for (const auto& family : std::filesystem::directory_iterator(kCorpus)) {
    if (!family.is_directory()) continue;
    EXPECT_TRUE(loaders().contains(family.path().filename().string())) << family.path() << ": no loader for it";
    for ([[maybe_unused]] const auto& file : std::filesystem::directory_iterator(family.path())) ++cases;
  }
  EXPECT_GE(cases, 200);
}

}  // namespace
}  // namespace mba
