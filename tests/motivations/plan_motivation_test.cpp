#include <gtest/gtest.h>

#include <algorithm>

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

// Ticks Plan once a second from 0 to `until` seconds, Obey first.
void tick_both(test::HandTickedWorld& w, Obey& o, PlanMotivation& p, int until) {
  for (int second = 0; second <= until; ++second) {
    w.clock.set(at_seconds(second));
    auto oc = w.context(w.obey);
    o.tick(oc);
    auto pc = w.context(w.plan);
    p.tick(pc);
  }
}

// Two Guards that cannot both be kept: the less valuable one is set aside
// (discouraged, still open, reconsidered at every call), not cancelled.
TEST_F(Plan, SetsTheLessValuableOfTwoClashingGuardsAsideWithoutCancellingIt) {
  Obey o{{{at_seconds(0), "g1", guard_request("p6", at_seconds(120), seconds(200), 10.0)},
          {at_seconds(0), "g2", guard_request("p1", at_seconds(150), seconds(200), 5.0)}},
         world};
  Settings on{"Plan", {{"enabled", true}}};
  PlanMotivation p{world, on};
  tick_both(*this, o, p, 5);
  const auto guards = open_tasks(dtw, "Guard");
  ASSERT_EQ(guards.size(), 2U) << "both Guards stay in the DTW";
  const auto& kept = guards[0].params.get<WaypointRef>("area")->name == "p6" ? guards[0] : guards[1];
  const auto& aside = guards[0].params.get<WaypointRef>("area")->name == "p6" ? guards[1] : guards[0];
  EXPECT_EQ(dtw.recommendation(plan, aside.id), Recommendation::Discourage) << "set aside";
  EXPECT_NE(dtw.recommendation(plan, kept.id), Recommendation::Discourage);
  auto proceeds = open_tasks(dtw, tasks::kProceedTo);
  ASSERT_EQ(proceeds.size(), 1U);
  EXPECT_EQ(proceeds[0].params.get<WaypointRef>("destination")->name, "p6") << "to the more valuable Guard";
}

// The run offers the robot's top speed (its max_speed): a Guard that only
// that speed reaches in time is planned, one that not even it reaches is
// given up to the instinctual sources.
class PlanAtTopSpeed : public Plan {
 protected:
  struct Outcome {
    std::vector<std::string> notices;   // kind: goal
    std::vector<std::string> proceeds;  // Plan's ProceedTo destinations
  };
  // A Guard at p8 from 33 s, the robot at p1 (33 m away, mba map path:
  // 17 s at 2 m/s, 66 s at 0.5), `top` offered.
  Outcome on_a_far_guard(double top) {
    stand_at("p1");
    Obey o{{{at_seconds(0), "g", guard_request("p8", at_seconds(33), seconds(60))}}, world};
    Settings on{"Plan", {{"enabled", true}}, {{"top_speed", top}}};
    PlanMotivation p{world, on};
    tick_both(*this, o, p, 3);
    EXPECT_EQ(open_tasks(dtw, "Guard").size(), 1U) << "not cancelled either way";
    Outcome out;
    for (const auto& n : p.take_notices()) out.notices.push_back(n.kind + ": " + n.goal);
    for (const auto& t : open_tasks(dtw, tasks::kProceedTo))
      if (t.source == plan) out.proceeds.push_back(t.params.get<WaypointRef>("destination")->name);
    return out;
  }
};

TEST_F(PlanAtTopSpeed, PlansAGuardOnlyTheOfferedTopSpeedReaches) {
  const Outcome out = on_a_far_guard(2.0);
  EXPECT_EQ(out.proceeds, std::vector<std::string>{"p8"});
  EXPECT_EQ(std::ranges::count(out.notices, "goal_cancelled: g"), 0);
}

TEST_F(PlanAtTopSpeed, GivesUpAGuardNotEvenTheTopSpeedReaches) {
  const Outcome out = on_a_far_guard(0.5);
  EXPECT_TRUE(out.proceeds.empty());
  EXPECT_EQ(std::ranges::count(out.notices, "goal_cancelled: g"), 1)
      << "the planner's goal is given up; the task is Select Task's";
}

// Jostled out of a Guard's radius while it guards (or not quite in), the
// robot is still there for the Guard, as it is for Obey's period watch:
// the plan is the rest of the period from where it stands, not a move
// first, which the rest of the period would no longer fit.
TEST_F(Plan, KeepsAGuardUnderWayWithTheRobotJustOutsideItsRadius) {
  const Vec2 beside = *world.position_of("p6") + Vec2{world.radius_of("p6") + WorldModel::kJostle / 2, 0.0};
  ASSERT_TRUE(world.is_near("p6", beside));
  ASSERT_FALSE(world.is_at("p6", beside));
  Obey o{{{at_seconds(0), "g", guard_request("p6", at_seconds(30), seconds(100))}}, world};
  auto oc = context(obey, beside);
  o.tick(oc);
  const auto guards = open_tasks(dtw, "Guard");
  ASSERT_EQ(guards.size(), 1U);
  dtw.set_status(guards[0].id, TaskStatus::Active);  // the robot is guarding
  Settings on{"Plan", {{"enabled", true}}};
  PlanMotivation p{world, on};
  std::vector<std::string> notices;
  for (int second = 40; second <= 45; ++second) {
    clock.set(at_seconds(second));
    auto c = context(plan, beside);
    p.tick(c);
    for (const auto& n : p.take_notices()) notices.push_back(n.kind + ": " + n.text);
  }
  EXPECT_GE(p.calls(), 1);
  EXPECT_EQ(p.failures(), 0);
  for (const auto& n : notices) EXPECT_EQ(n.find("goal_cancelled"), std::string::npos) << n;
  EXPECT_EQ(open_tasks(dtw, "Guard").size(), 1U);
  for (const auto& t : open_tasks(dtw, tasks::kProceedTo))
    EXPECT_EQ(t.params.get<WaypointRef>("destination")->name, "p6") << "the Guard's area, nowhere else";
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
