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
