#include <gtest/gtest.h>

#include "application/paper_application.hpp"
#include "hand_ticked_world.hpp"
#include "motivations/framework_tasks.hpp"
#include "motivations/obey.hpp"
#include "motivations/plan_motivation.hpp"
#include "motivations/task_queries.hpp"

namespace mba {
namespace {

// Plan on the office with the paper's application, ticked by hand.
class Plan : public ::testing::Test, protected test::HandTickedWorld {
 protected:
  std::size_t place_count() const { return places.waypoints.size() + (application.planning->dock_is_place ? 1 : 0); }
};

TEST_F(Plan, SweepsTheMapOnlyOnceSwitchedOn) {
  Settings off{"Plan", {{"enabled", false}}};
  PlanMotivation p{world, off};
  auto c = context(plan);
  p.tick(c);
  EXPECT_EQ(sweeps.made(), 0U) << "a run without the planner pays no sweep";
  p.set_enabled(true);
  auto on = context(plan);
  p.tick(on);
  EXPECT_EQ(sweeps.made(), place_count()) << "one per place, the table and the robot's distances sharing them";
  auto again = context(plan);
  p.tick(again);
  EXPECT_EQ(sweeps.made(), place_count());
}

TEST_F(Plan, SendsTheRobotToTheDeliveryAndStandsBackWhenSwitchedOff) {
  Obey o{{{at_seconds(0), "m", delivery_request("p3", "p8")}}, world};
  auto oc = context(obey);
  o.tick(oc);
  Settings on{"Plan", {{"enabled", true}}};
  PlanMotivation p{world, on};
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

// The paper's model has no dock among its places: a delivery to the dock
// is left to Select Task, and the other goals are planned as if it were not.
TEST_F(Plan, LeavesATaskAtAPlaceTheModelLacksToSelectTaskAndPlansTheRest) {
  Obey o{{{at_seconds(0), "m", delivery_request("p3", "p8")}, {at_seconds(0), "d", delivery_request("dock", "dock")}},
         world};
  auto oc = context(obey);
  o.tick(oc);
  Settings on{"Plan", {{"enabled", true}}};
  PlanMotivation p{world, on};
  std::vector<reactive::EngineNotice> notices;
  for (int second = 0; second < 5; ++second) {
    clock.set(at_seconds(second));
    auto c = context(plan);
    p.tick(c);
    for (auto& n : p.take_notices()) notices.push_back(std::move(n));
  }
  EXPECT_EQ(p.failures(), 0) << "no call stalls on the delivery no plan could meet";
  int unplannable = 0;
  for (const auto& n : notices) {
    EXPECT_NE(n.kind, "planner_stuck") << n.text;
    if (n.kind != "goal_unplannable") continue;
    ++unplannable;
    EXPECT_EQ(n.goal, "d");
    EXPECT_EQ(n.text, "d is left to Select Task: dock is no place of the planning model of paper");
  }
  EXPECT_EQ(unplannable, 1) << "said once";
  auto proceeds = open_tasks(dtw, tasks::kProceedTo);
  ASSERT_EQ(proceeds.size(), 1U);
  EXPECT_EQ(proceeds[0].params.get<WaypointRef>("destination")->name, "p3") << "the other delivery is planned";
}

TEST_F(Plan, RefusesToBeSwitchedOnForAnApplicationWithoutAPlanningModel) {
  app::Application no_model = application;
  no_model.planning.reset();
  const WorldModel bare{places, costs, no_model, sweeps};
  Settings on{"Plan", {{"enabled", true}}};
  EXPECT_THROW((PlanMotivation{bare, on}), std::invalid_argument);
  Settings off{"Plan", {{"enabled", false}, {"speed", 0.3}}};
  EXPECT_NO_THROW((PlanMotivation{bare, off}));
  EXPECT_NO_THROW(off.check()) << "its settings are declared with or without a planning model";
}

}  // namespace
}  // namespace mba
