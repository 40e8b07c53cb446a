#include <gtest/gtest.h>

#include "core/parameters.hpp"
#include "core/task_types.hpp"

namespace mba {
namespace {

TEST(Parameters, KeepOrderAndReplaceInPlace) {
  Parameters p{{"from", WaypointRef{"p3"}}, {"to", WaypointRef{"p8"}}};
  p.set("from", WaypointRef{"p1"});
  ASSERT_EQ(p.size(), 2U);
  EXPECT_EQ(p.begin()->first, "from");
  EXPECT_EQ(p.get<WaypointRef>("from")->name, "p1");
  EXPECT_EQ(p.get<Vec2>("from"), nullptr);
  EXPECT_EQ(p.find("nowhere"), nullptr);
}

TEST(Parameters, FormatEachKindAsTheTracePrintsIt) {
  EXPECT_EQ(format_value(WaypointRef{"p6"}), "p6");
  EXPECT_EQ(format_value(Vec2{1.5, 2.0}), "(1.5,2)");
  EXPECT_EQ(format_value(at_seconds(480)), "08:00");
  EXPECT_EQ(format_value(seconds(200)), "200s");
  EXPECT_EQ(format_value(0.25), "0.25");
  EXPECT_EQ(format_value(std::string{"hello"}), "hello");
  EXPECT_EQ(kind_of(seconds(1)), ParamKind::Interval);
  EXPECT_EQ(to_string(ParamKind::Interval), "duration");
}

TEST(Parameters, ExactTextReadsBackAsTheSameValue) {
  // What a request sent as text (the network's, `mba request`) carries:
  // every kind back to the very value, fractions and all.
  const std::vector<ParamValue> values{
      WaypointRef{"p6"}, Vec2{0.1, -2.0 / 3.0}, at_seconds(259.5), at_seconds(1.0 / 3.0),
      seconds(360),      seconds(0.001),        0.1 + 0.2,         std::string{"a b, c"}};
  for (const ParamValue& v : values) {
    const auto back = parse_value(kind_of(v), exact_text(v));
    ASSERT_TRUE(back) << exact_text(v);
    EXPECT_EQ(*back, v) << exact_text(v);
  }
  EXPECT_EQ(exact_text(at_seconds(259.5)), "259.5");
  EXPECT_EQ(exact_text(Vec2{1.5, 2.0}), "1.5,2");
}

class TaskTypes : public ::testing::Test {
 protected:
  void SetUp() override {
    types.add({"Guard",
               "G",
               {{"area", ParamKind::Waypoint, true, true}, {"duration", ParamKind::Interval, false, false}},
               false,
               {}});
  }
  TaskTypeRegistry types;
};

TEST_F(TaskTypes, AcceptParametersThatFit) {
  EXPECT_EQ(types.check("Guard", {{"area", WaypointRef{"p6"}}}), std::nullopt);
  EXPECT_EQ(types.check("Guard", {{"area", WaypointRef{"p6"}}, {"duration", seconds(200)}}), std::nullopt);
}

TEST_F(TaskTypes, SayWhatIsWrongWithParameters) {
  EXPECT_EQ(types.check("Guard", {}), "Guard: missing parameter 'area' (waypoint)");
  EXPECT_EQ(types.check("Guard", {{"area", 3.0}}), "Guard: parameter 'area' must be a waypoint, not a number");
  EXPECT_EQ(types.check("Guard", {{"area", WaypointRef{"p6"}}, {"colour", std::string{"red"}}}),
            "Guard: unknown parameter 'colour'");
  EXPECT_EQ(types.check("Dance", {}), "unknown task type 'Dance'");
}

TEST_F(TaskTypes, RefuseDuplicatesAndNameTheKnownOnes) {
  EXPECT_THROW(types.add({"Guard", "X", {}, false, {}}), std::invalid_argument);
  EXPECT_THROW(types.add({"Other", "G", {}, false, {}}), std::invalid_argument);
  try {
    (void)types.at("Dance");
    FAIL() << "expected an exception";
  } catch (const std::out_of_range& e) {
    EXPECT_STREQ(e.what(), "unknown task type 'Dance' (known: Guard)");
  }
  EXPECT_EQ(types.at("Guard").letter, "G");
}

}  // namespace
}  // namespace mba
