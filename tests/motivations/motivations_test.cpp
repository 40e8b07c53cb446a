#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>

#include "application/paper_application.hpp"
#include "hand_ticked_world.hpp"
#include "motivations/explore.hpp"
#include "motivations/framework_tasks.hpp"
#include "motivations/obey.hpp"
#include "motivations/select_task.hpp"
#include "motivations/survive.hpp"
#include "motivations/task_queries.hpp"

namespace mba {
namespace {

// The office's waypoints and a workspace with the paper's sources.
class Motivations : public ::testing::Test, protected test::HandTickedWorld {};

TEST_F(Motivations, ObeyMakesTasksAtTheirTimesAndCancelsThem) {
  Obey o{{{at_seconds(10), "g", guard_request("p6", at_seconds(100), seconds(50))},
          {at_seconds(20), "m", delivery_request("p3", "p8")},
          {at_seconds(30), "c", CancelRequest{"m"}}},
         world};
  auto c = context(obey);
  o.tick(c);
  EXPECT_TRUE(dtw.query().empty());
  clock.set(at_seconds(20));
  auto c2 = context(obey);
  o.tick(c2);
  EXPECT_THAT(open_types(), ::testing::ElementsAre("Guard", "Deliver-Message"));
  EXPECT_TRUE(is_desired(dtw, o.tasks_by_request().at("g")));
  clock.set(at_seconds(30));
  auto c3 = context(obey);
  o.tick(c3);
  EXPECT_EQ(dtw.find(o.tasks_by_request().at("m"))->status, TaskStatus::Cancelled);
}

TEST_F(Motivations, SelectTaskProceedsToTheNearestNextPlace) {
  Obey o{{{at_seconds(0), "g", guard_request("p6", at_seconds(100), seconds(50))},
          {at_seconds(0), "m", delivery_request("p3", "p8")}},
         world};
  auto oc = context(obey);
  o.tick(oc);
  Settings defaults{"Select Task", {}};
  SelectTask st{world, defaults};
  auto c = context(select, {20.0, 10.0});  // in the corridor: p3 is nearer than p6
  st.tick(c);
  const auto proceeds = open_tasks(dtw, tasks::kProceedTo);
  ASSERT_EQ(proceeds.size(), 1U);
  EXPECT_EQ(proceeds[0].params.get<WaypointRef>("destination")->name, "p3");
  EXPECT_EQ(proceeds[0].parent, o.tasks_by_request().at("m"));
  auto far = context(select, {34.0, 12.5});  // by p6: now the Guard is nearer
  st.tick(far);
  const auto now = open_tasks(dtw, tasks::kProceedTo);
  ASSERT_EQ(now.size(), 1U);
  EXPECT_EQ(now[0].params.get<WaypointRef>("destination")->name, "p6");
}

// The nearest as the crow flies may change back and forth on the way (a
// corridor that leads away first): after three turns back to where it gave
// up going, Select Task keeps to its journey, or the robot never arrives.
TEST_F(Motivations, SelectTaskStopsTurningBackAndForthAndKeepsToItsJourney) {
  Obey o{{{at_seconds(0), "a", delivery_request("p1", "p8")}, {at_seconds(0), "b", delivery_request("p3", "p8")}},
         world};
  auto oc = context(obey);
  o.tick(oc);
  Settings defaults{"Select Task", {}};
  SelectTask st{world, defaults};
  const auto going_to = [&](Vec2 robot) {
    auto c = context(select, robot);
    st.tick(c);
    const auto proceeds = open_tasks(dtw, tasks::kProceedTo);
    return proceeds.size() == 1U ? proceeds[0].params.get<WaypointRef>("destination")->name : std::string{"?"};
  };
  const Vec2 by_p1{8.0, 4.5};   // p1 (3.25, 4.5) is the nearer
  const Vec2 by_p3{18.0, 4.5};  // p3 (22.75, 4.5) is the nearer
  std::vector<std::string> way;
  for (int i = 0; i < 5; ++i) {
    way.push_back(going_to(by_p1));
    way.push_back(going_to(by_p3));
  }
  // p1, p3, then back to p1 (1), p3 (2), p1 (3): from then on, p1.
  EXPECT_THAT(way, ::testing::ElementsAre("p1", "p3", "p1", "p3", "p1", "p1", "p1", "p1", "p1", "p1"));
}

TEST_F(Motivations, SelectTaskStandsBackForARationalJourney) {
  Obey o{{{at_seconds(0), "m", delivery_request("p3", "p8")}}, world};
  auto oc = context(obey);
  o.tick(oc);
  const TaskId planned = dtw.add(plan, {std::string{tasks::kProceedTo}, {{"destination", WaypointRef{"p3"}}}, {}});
  dtw.recommend(plan, planned, Recommendation::Recommend);
  Settings defaults{"Select Task", {}};
  SelectTask st{world, defaults};
  auto c = context(select, {20.0, 10.0});
  st.tick(c);
  EXPECT_EQ(open_tasks(dtw, tasks::kProceedTo).size(), 1U) << "only the planner's";
}

TEST_F(Motivations, SurviveRecommendsAvoidAndRechargesWhenLow) {
  Settings defaults{"Survive", {}};
  Survive s{defaults};
  auto c = context(survive);
  s.start(c);
  EXPECT_THAT(open_types(), ::testing::ElementsAre("Avoid"));
  EXPECT_TRUE(is_desired(dtw, dtw.query().front().id));
  const TaskId other = dtw.add(select, {std::string{tasks::kProceedTo}, {{"destination", WaypointRef{"p3"}}}, {}});
  dtw.recommend(select, other, Recommendation::Recommend);
  percepts.battery = 0.2;
  auto low = context(survive);
  s.tick(low);
  EXPECT_EQ(open_tasks(dtw, tasks::kRecharge).size(), 1U);
  EXPECT_FALSE(is_desired(dtw, other)) << "charging preempts other journeys";
}

// Survive measures its drain over 20 m of corridor, at `per_metre`.
void drive_twenty_metres(Survive& s, ManualClock& clock, Percepts& percepts,
                         const std::function<MotivationContext(Vec2)>& context, double per_metre) {
  const double from = to_seconds(clock.now()) + 1.0;
  for (int i = 0; i <= 40; ++i) {
    clock.set(at_seconds(from + 0.5 * i));
    percepts.battery = 0.60 - per_metre * 0.5 * i;
    auto drive = context({3.25 + 0.5 * i, 4.5});
    s.tick(drive);
  }
}

TEST_F(Motivations, SurviveTurnsBackSoonerTheFartherTheDock) {
  const auto at = [&](Vec2 where) { return context(survive, where); };
  Settings defaults{"Survive", {}};
  Survive s{defaults, &world};
  drive_twenty_metres(s, clock, percepts, at, 0.004);
  EXPECT_TRUE(open_tasks(dtw, tasks::kRecharge).empty()) << "above the floor and near enough";
  // What the way back takes: the path's length times the drain, half as much
  // again, and 5 % left on arrival.
  const auto near = s.needed_to_dock({9.75, 3.0});
  const auto far = s.needed_to_dock({27.0, 15.5});
  ASSERT_TRUE(near && far);
  EXPECT_NEAR(*near, 0.05 + 1.5 * 0.004 * 1.5, 0.01);
  EXPECT_GT(*far, 0.05 + 1.5 * 0.004 * 25.0) << "p8 is more than 25 m from the dock by the corridors";
  EXPECT_LT(*far, 0.25) << "p8 is not 35 m from the dock";
  // At 28 %, above the floor, and what the way back from p8 takes is less:
  // no Recharge. (The same instant: the jump to p8 is no driving.)
  percepts.battery = 0.28;
  auto at_p8 = at({27.0, 15.5});
  s.tick(at_p8);
  EXPECT_TRUE(open_tasks(dtw, tasks::kRecharge).empty());
  // A robot that drains twice as fast: 38 % is plenty a step from the dock,
  // and too little at p8, though well above the floor.
  Settings steep_defaults{"Survive", {}};
  Survive steep{steep_defaults, &world};
  drive_twenty_metres(steep, clock, percepts, at, 0.008);
  percepts.battery = 0.38;
  auto near_dock = at({9.75, 3.0});
  steep.tick(near_dock);
  EXPECT_TRUE(open_tasks(dtw, tasks::kRecharge).empty()) << "38 % and the dock a step away";
  auto far_away = at({27.0, 15.5});
  steep.tick(far_away);
  EXPECT_EQ(open_tasks(dtw, tasks::kRecharge).size(), 1U) << "38 % would barely reach the dock from p8";
}

TEST_F(Motivations, ExploreWandersOnlyWhenThereIsNothingElseToDo) {
  Settings defaults{"Explore", {}};
  Explore e{defaults};
  auto c = context(explore);
  e.start(c);
  EXPECT_THAT(open_types(), ::testing::ElementsAre("Explore", "Localize", "Wander"));
  dtw.add(select, {std::string{tasks::kProceedTo}, {{"destination", WaypointRef{"p3"}}}, {}});
  auto busy = context(explore);
  e.tick(busy);
  EXPECT_THAT(open_types(), ::testing::ElementsAre("Explore", "Localize", "ProceedTo"));
}

TEST_F(Motivations, TheWorldModelKnowsWhereTasksNeedTheRobotNext) {
  Task d;
  d.type = std::string{"Deliver-Message"};
  d.params = {{"from", WaypointRef{"p3"}}, {"to", WaypointRef{"p8"}}, {"stage", std::string{"get"}}};
  EXPECT_EQ(world.next_location(d), "p3");
  d.params.set("stage", std::string{"give"});
  EXPECT_EQ(world.next_location(d), "p8");
  Task c;
  c.type = std::string{tasks::kRecharge};
  EXPECT_EQ(world.next_location(c), "dock");
  Task w;
  w.type = std::string{tasks::kWander};
  EXPECT_EQ(world.next_location(w), std::nullopt);
  Task g;
  g.type = "Guard";
  g.params = {{"area", WaypointRef{"p6"}}, {"start", at_seconds(10)}, {"duration", seconds(5)}};
  EXPECT_EQ(world.next_location(g), "p6");
  EXPECT_TRUE(world.is_high_level("Guard"));
  EXPECT_TRUE(world.is_high_level("Recharge"));
  EXPECT_FALSE(world.is_high_level("ProceedTo"));
}

}  // namespace
}  // namespace mba
