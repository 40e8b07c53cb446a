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

TEST(StayWindow, AGuardsStayIsItsPeriod) {
  Task guard;
  guard.type = "Guard";
  guard.params = {{"area", WaypointRef{"press"}}, {"start", at_seconds(300)}, {"duration", seconds(120)}};
  const StayWindow w = stay_window(*challenge().find("Guard"), guard);
  ASSERT_TRUE(w.opens && w.closes);
  EXPECT_EQ(*w.opens, at_seconds(300));
  EXPECT_EQ(*w.closes, at_seconds(420));
}

TEST(StayWindow, ARegistrationsStayIsTheDesksHours) {
  Task registration;
  registration.type = "Register";
  registration.params = {{"desk", WaypointRef{"desk"}}, {"opens", at_seconds(305)}, {"closes", at_seconds(946)}};
  const StayWindow w = stay_window(*challenge().find("Register"), registration);
  ASSERT_TRUE(w.opens && w.closes);
  EXPECT_EQ(*w.opens, at_seconds(305));
  EXPECT_EQ(*w.closes, at_seconds(946));
}

TEST(StayWindow, AStageWithoutHoursMayBeginAtOnce) {
  Task delivery;
  delivery.type = "Deliver-Message";
  delivery.params = {{"from", WaypointRef{"hall"}}, {"to", WaypointRef{"desk"}}, {"stage", std::string{"give"}}};
  const StayWindow w = stay_window(*challenge().find("Deliver-Message"), delivery);
  EXPECT_FALSE(w.opens);
  EXPECT_FALSE(w.closes);
}

}  // namespace
}  // namespace mba::app
