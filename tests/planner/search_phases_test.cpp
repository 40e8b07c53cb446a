#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "planner/search_phases.hpp"

namespace mba::planner {
namespace {

TEST(SearchPhases, ParsesEachKindInOrder) {
  const auto phases = parse_search_phases("beam:16,first:5,complete:1.5,greedy:3,hill");
  ASSERT_EQ(phases.size(), 5U);
  EXPECT_EQ(phases[0].kind, "beam");
  EXPECT_EQ(phases[0].parameter, 16.0);
  EXPECT_EQ(phases[1].kind, "first");
  EXPECT_EQ(phases[1].parameter, 5.0);
  EXPECT_EQ(phases[2].kind, "complete");
  EXPECT_EQ(phases[2].parameter, 1.5);
  EXPECT_EQ(phases[3].kind, "greedy");
  EXPECT_EQ(phases[3].parameter, 3.0);
  EXPECT_EQ(phases[4].kind, "hill");
  EXPECT_EQ(to_string(phases), "beam:16,first:5,complete:1.5,greedy:3,hill");
}

TEST(SearchPhases, TheDefaultsRoundTrip) {
  for (const auto& defaults : {one_agent_phases(), general_phases()}) {
    const auto again = parse_search_phases(to_string(defaults));
    ASSERT_EQ(again.size(), defaults.size());
    for (std::size_t i = 0; i < again.size(); ++i) {
      EXPECT_EQ(again[i].kind, defaults[i].kind);
      EXPECT_EQ(again[i].parameter, defaults[i].parameter);
    }
  }
}

struct BadPhases {
  const char* text;
  const char* says;
};

// CTest's names carry the parameter as printed: the schedule text, not bytes.
void PrintTo(const BadPhases& bad, std::ostream* out) { *out << '"' << bad.text << '"'; }

class SearchPhasesError : public ::testing::TestWithParam<BadPhases> {};

TEST_P(SearchPhasesError, NamesWhatIsWrong) {
  try {
    parse_search_phases(GetParam().text);
    FAIL() << "accepted '" << GetParam().text << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(GetParam().says));
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, SearchPhasesError,
                         ::testing::Values(BadPhases{"", "none given"}, BadPhases{"beam", "expected hill, beam:WIDTH"},
                                           BadPhases{"beam:x", "'x' is not a number"},
                                           BadPhases{"beam:0", "whole number from 1"},
                                           BadPhases{"beam:2.5", "whole number from 1"},
                                           BadPhases{"first:0.5", "at least 1"}, BadPhases{"greedy:0", "at least 1"},
                                           BadPhases{"dfs:3", "unknown kind 'dfs'"},
                                           BadPhases{"hill:2", "hill takes no parameter"},
                                           BadPhases{"beam:16,", "nothing after the last comma"},
                                           BadPhases{"beam:16,,first:5", "expected hill, beam:WIDTH"}),
                         [](const auto& param) { return "case" + std::to_string(param.index); });

}  // namespace
}  // namespace mba::planner
