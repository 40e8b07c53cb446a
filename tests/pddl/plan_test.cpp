#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "pddl/plan.hpp"
#include "pddl/syntax_error.hpp"

namespace mba::pddl {
namespace {

using ::testing::HasSubstr;

TEST(PddlPlan, ReadsTheIpcFormatWithComments) {
  const Plan plan = parse_plan(
      "; a plan\n"
      "0.000: (goto r p1 p3) [20.000]\n"
      "\n"
      "20.010:   (GET-MESSAGE r m1 p3)  [2]   ; picked up\n"
      "25: (wave r)\n",
      "plan.txt");
  ASSERT_EQ(plan.steps.size(), 3U);
  EXPECT_EQ(plan.steps[0].signature(), "(goto r p1 p3)");
  EXPECT_DOUBLE_EQ(*plan.steps[0].duration, 20.0);
  EXPECT_EQ(plan.steps[0].line, 2);
  EXPECT_EQ(plan.steps[1].action, "get-message");
  EXPECT_DOUBLE_EQ(plan.steps[1].time, 20.01);
  EXPECT_EQ(plan.steps[1].line, 4);
  EXPECT_FALSE(plan.steps[2].duration.has_value());
  EXPECT_DOUBLE_EQ(plan.makespan(), 25.0);
}

TEST(PddlPlan, WritesAndReadsBack) {
  Plan plan;
  plan.steps.push_back(PlanStep{0.0, "goto", {"r", "p1", "p2"}, 12.345678});
  plan.steps.push_back(PlanStep{12.365678, "guard", {"r", "g", "p2"}, 200.0});
  const std::string text = write_plan(plan);
  EXPECT_EQ(text,
            "0.000000: (goto r p1 p2) [12.345678]\n"
            "12.365678: (guard r g p2) [200.000000]\n");
  EXPECT_EQ(parse_plan(text, "x"), plan);
  EXPECT_EQ(write_plan(plan, 3), "0.000: (goto r p1 p2) [12.346]\n12.366: (guard r g p2) [200.000]\n");
}

TEST(PddlPlan, SplitsTheSeveralPlansOfAnAnytimePlanner) {
  const auto plans = parse_plans(
      "; Plan found with metric 30\n"
      "0.000: (a) [10.000]\n10.010: (b) [20.000]\n"
      "; Plan found with metric 20\n"
      "0.000: (b) [20.000]\n"
      "5.000: (d) [1.000]\n"
      "0.000: (c) [5.000]\n",
      "out");
  ASSERT_EQ(plans.size(), 3U);  // the third starts where time goes back without an announcement
  EXPECT_EQ(plans[0].steps.size(), 2U);
  EXPECT_EQ(plans[1].steps.size(), 2U);
  EXPECT_DOUBLE_EQ(plans[0].makespan(), 30.01);
}

struct BadLine {
  const char* text;
  const char* where;
  const char* says;
};

void PrintTo(const BadLine& b, std::ostream* os) { *os << '"' << b.says << '"'; }

class PddlPlanErrors : public ::testing::TestWithParam<BadLine> {};

TEST_P(PddlPlanErrors, NameTheLineAndColumn) {
  try {
    parse_plan(GetParam().text, "plan.txt");
    FAIL() << "accepted: " << GetParam().text;
  } catch (const SyntaxError& e) {
    EXPECT_THAT(e.what(), HasSubstr(std::string("plan.txt:") + GetParam().where + ":"));
    EXPECT_THAT(e.what(), HasSubstr(GetParam().says));
  }
}

INSTANTIATE_TEST_SUITE_P(Lines, PddlPlanErrors,
                         ::testing::Values(BadLine{"0.0: (a) [1]\nhello\n", "2:1", "expected a start time"},
                                           BadLine{"1.0 (a) [1]", "1:5", "expected ':'"},
                                           BadLine{"1.0: a [1]", "1:6", "expected '('"},
                                           BadLine{"1.0: (a [1]", "1:9", "expected an object name"},
                                           BadLine{"1.0: () [1]", "1:7", "expected an action name"},
                                           BadLine{"1.0: (a) [x]", "1:11", "expected a duration"},
                                           BadLine{"1.0: (a) [1", "1:12", "expected ']'"},
                                           BadLine{"1.0: (a) [-1]", "1:14", "cannot be negative"},
                                           BadLine{"-1.0: (a) [1]", "1:14", "before time 0"},
                                           BadLine{"1.0: (a) [1] extra", "1:14", "unexpected 'extra'"}));

}  // namespace
}  // namespace mba::pddl
