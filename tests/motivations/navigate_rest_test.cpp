// Navigate and Rest, ticked by hand on the office: the journeys Navigate
// makes of a ProceedTo, and the stays Rest keeps for a Guard.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hand_ticked_world.hpp"
#include "motivations/framework_tasks.hpp"
#include "motivations/navigate.hpp"
#include "motivations/obey.hpp"
#include "motivations/rest.hpp"
#include "motivations/task_queries.hpp"

namespace mba {
namespace {

class HandTicked : public ::testing::Test, protected test::HandTickedWorld {
 protected:
  TaskId proceed_to(const std::string& place) {
    const TaskId id = dtw.add(select, {std::string{tasks::kProceedTo}, {{"destination", WaypointRef{place}}}, {}});
    dtw.recommend(select, id, Recommendation::Recommend);
    return id;
  }
  std::vector<Task> gotos() const { return open_tasks(dtw, tasks::kGoto); }
  // A Guard at p6 from 100 s to 150 s, requested at 0 s as a user would.
  TaskId guard_at_p6() {
    Obey o{{{at_seconds(0), "g", guard_request("p6", at_seconds(100), seconds(50))}}, world};
    auto c = context(obey);
    o.tick(c);
    return o.tasks_by_request().at("g");
  }
};

TEST_F(HandTicked, NavigateDrivesAProceedToLegByLegToItsPlace) {
  Settings defaults{"Navigate", {}};
  Navigate n{world, defaults};
  stand_at("p1");
  const TaskId proceed = proceed_to("p6");
  int legs = 0;
  Vec2 last_target;
  for (int tick = 0; tick < 100 && dtw.find(proceed)->is_open(); ++tick) {
    auto c = context(navigate);
    n.tick(c);
    const auto open = gotos();
    if (!dtw.find(proceed)->is_open()) break;
    ASSERT_EQ(open.size(), 1U) << "one leg at a time";
    EXPECT_EQ(open[0].parent, proceed);
    EXPECT_TRUE(is_desired(dtw, open[0].id));
    last_target = *open[0].params.get<Vec2>("target");
    ++legs;
    dtw.set_status(open[0].id, TaskStatus::Succeeded);  // the behavior got there
  }
  EXPECT_EQ(dtw.find(proceed)->status, TaskStatus::Succeeded);
  EXPECT_GE(legs, 2) << "p1 to p6 is no straight line in the office";
  EXPECT_LT(distance(last_target, *world.position_of("p6")), 1e-9) << "the last leg ends at the place";
}

TEST_F(HandTicked, NavigateEndsAJourneyAtOnceWhereTheRobotIsAlreadyThere) {
  Settings defaults{"Navigate", {}};
  Navigate n{world, defaults};
  stand_at("p3");
  const TaskId proceed = proceed_to("p3");
  auto c = context(navigate);
  n.tick(c);
  EXPECT_EQ(dtw.find(proceed)->status, TaskStatus::Succeeded);
  EXPECT_TRUE(gotos().empty());
}

TEST_F(HandTicked, NavigateReplansAFailedLegAndGivesUpAfterItsReplans) {
  Settings one_replan{"Navigate", {{"max_replans", 1}}};
  Navigate n{world, one_replan};
  stand_at("p1");
  const TaskId proceed = proceed_to("p6");
  auto first = context(navigate);
  n.tick(first);
  ASSERT_EQ(gotos().size(), 1U);
  dtw.set_status(gotos()[0].id, TaskStatus::Failed);
  auto second = context(navigate);
  n.tick(second);
  ASSERT_EQ(gotos().size(), 1U) << "a new plan's first leg";
  EXPECT_TRUE(dtw.find(proceed)->is_open());
  dtw.set_status(gotos()[0].id, TaskStatus::Failed);
  auto third = context(navigate);
  n.tick(third);
  EXPECT_EQ(dtw.find(proceed)->status, TaskStatus::Failed) << "max_replans 1: the second failure ends it";
}

TEST_F(HandTicked, RestKeepsTheRobotAtAGuardThroughItsPeriodAndCompletesIt) {
  const TaskId guard = guard_at_p6();
  Settings defaults{"Rest", {}};
  RestMotivation r{world, defaults};
  stand_at("p6");
  for (int s = 0; s <= 160; ++s) {
    clock.set(at_seconds(s));
    auto c = context(rest);
    r.tick(c);
    const auto stays = open_tasks(dtw, tasks::kRest);
    if (s >= 100 && s < 150) {
      ASSERT_EQ(stays.size(), 1U) << "at " << s << " s, inside the period";
      EXPECT_EQ(stays[0].parent, guard);
      EXPECT_TRUE(is_desired(dtw, stays[0].id));
    }
    if (!dtw.find(guard)->is_open()) {
      EXPECT_GE(s, 150) << "not before the period's end";
      break;
    }
  }
  EXPECT_EQ(dtw.find(guard)->status, TaskStatus::Succeeded);
  EXPECT_TRUE(open_tasks(dtw, tasks::kRest).empty()) << "the stay ends with the Guard";
}

TEST_F(HandTicked, RestFailsAGuardWhosePeriodPassedWithTheRobotAway) {
  const TaskId guard = guard_at_p6();
  Settings defaults{"Rest", {}};
  RestMotivation r{world, defaults};
  stand_at("p1");
  for (int s = 0; s <= 200 && dtw.find(guard)->is_open(); s += 5) {
    clock.set(at_seconds(s));
    auto c = context(rest);
    r.tick(c);
    EXPECT_TRUE(open_tasks(dtw, tasks::kRest).empty()) << "no stay away from the area, at " << s << " s";
  }
  EXPECT_EQ(dtw.find(guard)->status, TaskStatus::Failed);
}

}  // namespace
}  // namespace mba
