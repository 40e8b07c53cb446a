// Where a task's recipe stands and when its stay may begin and must end:
// what Rest waits for and what Plan discourages an early stay by.
#include <gtest/gtest.h>

#include "application/application_file.hpp"
#include "application/recipe.hpp"

namespace mba::app {
namespace {

const Application& challenge() {
  static const Application app =
      load_application(std::filesystem::path{MBA_SOURCE_DIR} / "applications" / "challenge.yaml");
  return app;
}

// The window of a task of the Challenge's `type` with `params`.
StayWindow window_of(const std::string& type, Parameters params) {
  Task task;
  task.type = type;
  task.params = std::move(params);
  return stay_window(*challenge().find(type), task);
}

TEST(StayWindow, AGuardsStayIsItsPeriod) {
  const StayWindow w =
      window_of("Guard", {{"area", WaypointRef{"press"}}, {"start", at_seconds(300)}, {"duration", seconds(120)}});
  ASSERT_TRUE(w.opens && w.closes);
  EXPECT_EQ(*w.opens, at_seconds(300));
  EXPECT_EQ(*w.closes, at_seconds(420));
}

TEST(StayWindow, ARegistrationsStayIsTheDesksHours) {
  const StayWindow w =
      window_of("Register", {{"desk", WaypointRef{"desk"}}, {"opens", at_seconds(305)}, {"closes", at_seconds(946)}});
  ASSERT_TRUE(w.opens && w.closes);
  EXPECT_EQ(*w.opens, at_seconds(305));
  EXPECT_EQ(*w.closes, at_seconds(946));
}

TEST(StayWindow, AStageWithoutHoursMayBeginAtOnce) {
  const StayWindow w = window_of(
      "Deliver-Message", {{"from", WaypointRef{"hall"}}, {"to", WaypointRef{"desk"}}, {"stage", std::string{"give"}}});
  EXPECT_FALSE(w.opens);
  EXPECT_FALSE(w.closes);
}

}  // namespace
}  // namespace mba::app
