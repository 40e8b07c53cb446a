#include <gtest/gtest.h>

#include "application/paper_application.hpp"
#include "motivations/framework_tasks.hpp"
#include "motivations/obey.hpp"
#include "motivations/plan_motivation.hpp"
#include "motivations/task_queries.hpp"

namespace mba {
namespace {

// Plan on the office with the paper's application, ticked by hand.
class Plan : public ::testing::Test {
 protected:
  Plan() { tasks::register_tasks(types, application); }
  MotivationContext context(SourceId self, Vec2 robot = {3.25, 4.5}) {
    percepts.odometry = {robot, 0.0};
    return {dtw, self, percepts, clock.now()};
  }
  std::size_t places() const { return places_map.waypoints.size() + (application.planning->dock_is_place ? 1 : 0); }

  nav::WaypointMap places_map = nav::load_waypoints(MBA_SOURCE_DIR "/maps/office.waypoints.yaml");
  nav::CostMap costs{places_map.map.grid, {.robot_radius = 0.32}};
  app::Application application = app::paper_application();
  nav::SweepCache sweeps{costs};
  WorldModel world{places_map, costs, application, sweeps};
  TaskTypeRegistry types;
  SourceRegistry sources;
  SourceId obey = sources.add({"Obey", "O", SourceKind::Instinctual});
  SourceId plan = sources.add({"Plan", "P", SourceKind::Rational});
  ManualClock clock;
  TaskWorkspace dtw{types, sources, clock};
  Percepts percepts;
};

TEST_F(Plan, SweepsTheMapOnlyOnceSwitchedOn) {
  PlanMotivation p{world, {{"enabled", false}}};
  auto c = context(plan);
  p.tick(c);
  EXPECT_EQ(sweeps.made(), 0U) << "a run without the planner pays no sweep";
  p.set_enabled(true);
  auto on = context(plan);
  p.tick(on);
  EXPECT_EQ(sweeps.made(), places()) << "one per place, the table and the robot's distances sharing them";
  auto again = context(plan);
  p.tick(again);
  EXPECT_EQ(sweeps.made(), places());
}

TEST_F(Plan, SendsTheRobotToTheDeliveryAndStandsBackWhenSwitchedOff) {
  Obey o{{{at_seconds(0), "m", DeliverRequest{"p3", "p8"}}}, world};
  auto oc = context(obey);
  o.tick(oc);
  PlanMotivation p{world, {{"enabled", true}}};
  for (int second = 0; second < 5 && p.calls() == 0; ++second) {
    clock.set(at_seconds(second));
    auto c = context(plan);
    p.tick(c);
  }
  EXPECT_GE(p.calls(), 1) << "the planner was called within the first seconds";
  EXPECT_EQ(p.failures(), 0);
  auto proceeds = open_tasks(dtw, tasks::kProceedTo);
  ASSERT_EQ(proceeds.size(), 1U);
  EXPECT_EQ(proceeds[0].source, plan);
  EXPECT_EQ(proceeds[0].params.get<WaypointRef>("destination")->name, "p3") << "the message is got first";
  EXPECT_TRUE(is_desired(dtw, proceeds[0].id));
  p.set_enabled(false);
  auto off = context(plan);
  p.tick(off);
  EXPECT_TRUE(open_tasks(dtw, tasks::kProceedTo).empty()) << "switched off, Plan withdraws what it asked for";
}

TEST_F(Plan, RefusesToBeSwitchedOnForAnApplicationWithoutAPlanningModel) {
  app::Application no_model = application;
  no_model.planning.reset();
  const WorldModel bare{places_map, costs, no_model, sweeps};
  EXPECT_THROW((PlanMotivation{bare, {{"enabled", true}}}), std::invalid_argument);
  EXPECT_NO_THROW((PlanMotivation{bare, {{"enabled", false}}}));
}

}  // namespace
}  // namespace mba
