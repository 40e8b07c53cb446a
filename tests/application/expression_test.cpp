#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "application/atom_template.hpp"
#include "application/expression.hpp"

namespace mba::app {
namespace {

std::optional<double> values(std::string_view name) {
  if (name == "start") return 100.0;
  if (name == "duration") return 60.0;
  if (name == "now") return 130.0;
  return std::nullopt;
}

TEST(Expression, WorksOutNumbersFromNames) {
  EXPECT_DOUBLE_EQ(Expression::parse("{start} - 10").evaluate(values), 90.0);
  EXPECT_DOUBLE_EQ(Expression::parse("{start} + {duration} * 2").evaluate(values), 220.0) << "* before +";
  EXPECT_DOUBLE_EQ(Expression::parse("({start} + {duration}) / 2").evaluate(values), 80.0);
  EXPECT_DOUBLE_EQ(Expression::parse("-{start} + 1").evaluate(values), -99.0);
  EXPECT_DOUBLE_EQ(Expression::parse("max(0.1, {start} + {duration} - {now} - 0.05)").evaluate(values), 29.95);
  EXPECT_DOUBLE_EQ(Expression::parse("min(3, 1, 2)").evaluate(values), 1.0);
  EXPECT_DOUBLE_EQ(Expression::parse("2.5e1").evaluate(values), 25.0);
  EXPECT_THAT(Expression::parse("{start} + {duration} - {start}").names(), ::testing::ElementsAre("start", "duration"));
}

TEST(Expression, BadTextIsRefusedWithItsColumn) {
  for (const char* text : {"", "{start} -", "({start}", "{start", "{}", "max 1", "min(1 2)", "3 4", "x"}) {
    try {
      (void)Expression::parse(text);
      ADD_FAILURE() << "accepted '" << text << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr("column")) << text;
    }
  }
}

// Hostile formulas are refused, never followed down until the stack ends.
TEST(Expression, NestingAndLengthHaveLimitsThatAFormulaNeverMeets) {
  const auto refusal = [](const std::string& text) -> std::string {
    try {
      (void)Expression::parse(text);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "accepted";
  };
  const auto nested = [](int depth, const std::string& open, const std::string& close) {
    std::string text;
    for (int i = 0; i < depth; ++i) text += open;
    text += "1";
    for (int i = 0; i < depth; ++i) text += close;
    return text;
  };
  EXPECT_DOUBLE_EQ(Expression::parse(nested(64, "(", ")")).evaluate(values), 1.0);
  EXPECT_THAT(refusal(nested(65, "(", ")")), ::testing::HasSubstr("nested deeper than 64 levels"));
  EXPECT_THAT(refusal(nested(65, "max(0, ", ")")), ::testing::HasSubstr("nested deeper than 64 levels"));
  EXPECT_THAT(refusal(nested(65, "-", "")), ::testing::HasSubstr("nested deeper than 64 levels"));
  const std::string deep = nested(20'000, "(", ")");
  const std::string why = refusal(deep);
  EXPECT_THAT(why, ::testing::HasSubstr("longer than 4096 characters"));
  EXPECT_LT(why.size(), 200U) << "the message shows the formula's beginning, not all of it";
  // A chain of 2,000 additions is as long as allowed and still evaluates.
  std::string chain = "1";
  for (int i = 0; i < 2'000; ++i) chain += "+1";
  EXPECT_DOUBLE_EQ(Expression::parse(chain).evaluate(values), 2'001.0);
}

TEST(Expression, AnUnknownNameIsAnError) {
  EXPECT_THROW((void)Expression::parse("{later}").evaluate(values), std::out_of_range);
}

TEST(AtomTemplate, FillsItsSlotsAndKeepsItsNames) {
  const AtomTemplate t = AtomTemplate::parse(" (Guard-At {id} {area} dock) ");
  EXPECT_EQ(t.predicate(), "guard-at");
  EXPECT_EQ(t.arity(), 3U);
  EXPECT_THAT(t.slots(), ::testing::ElementsAre("id", "area"));
  const pddl::Atom a = t.fill([](std::string_view slot) { return slot == "id" ? std::string{"g1"} : "p6"; });
  EXPECT_EQ(a.name, "guard-at");
  EXPECT_THAT(a.args, ::testing::ElementsAre("g1", "p6", "dock"));
}

TEST(AtomTemplate, BadTextIsRefused) {
  for (const char* text : {"", "guard-at {id}", "()", "(guard-at {id} (x))", "(guard-at {id}", "(a {b c})", "(a {})"})
    EXPECT_THROW((void)AtomTemplate::parse(text), std::invalid_argument) << text;
}

}  // namespace
}  // namespace mba::app
