// End-to-end runs with the reactive planner as the Plan motivation: the
// paper's trials 2 and 3, and the planner meeting what the world does.
#include <algorithm>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "peer_planners.hpp"
#include "run_helpers.hpp"

namespace mba {
namespace {

using ::testing::HasSubstr;

// Plan's ProceedTo tasks, as (time, destination).
std::vector<std::pair<double, std::string>> plan_journeys(const RunFiles& r) {
  std::vector<std::pair<double, std::string>> out;
  for (const auto& e : events_named(r, "task_added"))
    if (e["type"] == "ProceedTo" && e["source"] == "Plan")
      out.emplace_back(e["t"].get<double>(), e["params"]["destination"]["waypoint"].get<std::string>());
  return out;
}

TEST(Trial2, GetsTheMessageGuardsOnTimeThenDelivers) {
  const RunFiles r = run("aaai/trial2.yaml", "_table2");
  constexpr double kGuardStart = 4 * 60 + 19;
  constexpr double kGuardEnd = kGuardStart + 360;
  EXPECT_EQ(task(r, "guard1")["status"], "completed");
  EXPECT_EQ(task(r, "guard1")["on_time"], true);
  EXPECT_EQ(task(r, "msg1")["status"], "completed");
  // The message is got at p3 before the Guard; the delivery at p8 after it.
  const double got = message_got_at(r, "msg1");
  EXPECT_GT(got, 150.0);
  EXPECT_LT(got, kGuardStart);
  EXPECT_GT(task(r, "msg1")["completed_at_s"].get<double>(), kGuardEnd);
  // The planner sends it to p3, back to p6 (not on to p8), then to p8 after the Guard.
  std::vector<std::string> after_request;
  for (const auto& [t, where] : plan_journeys(r))
    if (t >= 150.0) after_request.push_back(where);
  EXPECT_THAT(after_request, ::testing::ElementsAre("p3", "p6", "p8"));
  // The first call after the request plans for it (one before may replan
  // at the speed the robot was measured to make).
  const auto calls = events_named(r, "planner_call");
  const auto first_after =
      std::ranges::find_if(calls, [](const auto& e) { return e["t"].template get<double>() >= 150.0; });
  ASSERT_NE(first_after, calls.end());
  EXPECT_THAT((*first_after)["summary"].get<std::string>(), HasSubstr("new goal msg1"));
  // Each planning a first plan and its anytime improvement.
  EXPECT_GE(r.summary["planner"]["calls"].get<int>(), static_cast<int>(calls.size()));
  EXPECT_EQ(r.summary["collisions"], 0);
}

TEST(Trial2, WithoutThePlannerTheMessageWaitsForTheGuard) {
  const RunFiles r = run("aaai/trial2.yaml", "_off", false);
  EXPECT_EQ(task(r, "guard1")["on_time"], true);
  EXPECT_GT(message_got_at(r, "msg1"), 4 * 60 + 19 + 360.0) << "Select Task alone: p3 only after the Guard";
  EXPECT_TRUE(plan_journeys(r).empty());
  EXPECT_EQ(r.summary["planner"]["calls"], 0);
}

TEST(Trial2, TheSameSeedGivesByteIdenticalFiles) {
  const RunFiles a = run("aaai/trial2.yaml", "_same_a");
  const RunFiles b = run("aaai/trial2.yaml", "_same_b");
  EXPECT_EQ(read(a.dir / "events.jsonl"), read(b.dir / "events.jsonl"));
  EXPECT_EQ(read(a.dir / "trace.txt"), read(b.dir / "trace.txt"));
}

TEST(Trial3, ThePlannerSwitchedOnTakesTheRobotToTheLastGuard) {
  const RunFiles r = run("aaai/trial3.yaml", "_table3");
  for (const char* id : {"guard1", "msg1", "msg2", "guard2"}) EXPECT_EQ(task(r, id)["status"], "completed") << id;
  EXPECT_EQ(task(r, "guard1")["on_time"], true);
  EXPECT_EQ(task(r, "guard2")["on_time"], true);
  // Inhibited until 21:35: no call before; then it plans and leads to p6.
  const auto calls = events_named(r, "planner_call");
  ASSERT_FALSE(calls.empty());
  EXPECT_GE(calls.front()["t"].get<double>(), 21 * 60 + 35.0);
  const auto journeys = plan_journeys(r);
  ASSERT_FALSE(journeys.empty());
  EXPECT_EQ(journeys.back().second, "p6");
  EXPECT_EQ(stays(r).back(), "p6");
}

TEST(BlockedCorridor, AnActionTimesOutAndThePlanChanges) {
  const RunFiles r = run("planner/blocked_corridor.yaml");
  bool timed_out = false;
  double when = 0.0;
  for (const auto& e : events_named(r, "planner_call")) {
    if (e["summary"].get<std::string>().find(" p7) timed out") != std::string::npos) {
      timed_out = true;
      when = e["t"].get<double>();
    }
  }
  ASSERT_TRUE(timed_out);
  const auto cancelled = events_named(r, "goal_cancelled");
  ASSERT_EQ(cancelled.size(), 1U);
  EXPECT_EQ(cancelled[0]["goal"], "guard1");
  // Given up when a plan from where the robot is no longer reaches it in
  // time, at the timeout or when the sensed state shows it late.
  EXPECT_THAT(cancelled[0]["summary"].get<std::string>(), HasSubstr("no plan reaches it"));
  // Given up as a goal, not cancelled: left to the others, it fails on its
  // own, the corridor still blocked.
  EXPECT_EQ(task(r, "guard1")["status"], "failed");
  EXPECT_EQ(task(r, "msg1")["status"], "completed");
  // Before: east to p7; after the timeout: west, for the delivery.
  const auto journeys = plan_journeys(r);
  ASSERT_GE(journeys.size(), 2U);
  EXPECT_EQ(journeys.front().second, "p7");
  bool west_after = false;
  for (const auto& [t, where] : journeys) west_after = west_after || (t >= when && where == "p5");
  EXPECT_TRUE(west_after);
  EXPECT_EQ(r.summary["collisions"], 0);
}

// A Guard no plan reaches on time is given up as a goal, not cancelled:
// its task stays open below the plan, and the second Guard at the same
// place, requested while the robot is away, is still a goal the planner
// takes and keeps on time (cancelling the first used to cancel both).
TEST(LateGuard, AGuardGivenUpStaysOpenAndTheNextOneThereIsKeptOnTime) {
  const RunFiles r = run("planner/late_guard.yaml");
  const auto cancelled = events_named(r, "goal_cancelled");
  ASSERT_FALSE(cancelled.empty());
  EXPECT_EQ(cancelled[0]["goal"], "guard1");
  EXPECT_NE(task(r, "guard1")["status"], "cancelled");
  EXPECT_EQ(task(r, "guard2")["status"], "completed");
  EXPECT_EQ(task(r, "guard2")["on_time"], true);
  for (const char* id : {"msg1", "msg2", "msg3"}) EXPECT_EQ(task(r, id)["status"], "completed") << id;
}

TEST(MeasuredSpeed, PlansAtTheSpeedTheRobotMakesAndGetsTheMessageOnTheWay) {
  const RunFiles r = run("planner/measured_speed.yaml");
  bool replanned_at_measured_speed = false;
  for (const auto& e : events_named(r, "planner_call"))
    replanned_at_measured_speed |= e["summary"].get<std::string>().starts_with("the robot makes ");
  EXPECT_TRUE(replanned_at_measured_speed);
  // At the configured 0.4 m/s msg1 was got at 1156 s, after guard3.
  constexpr double kGuard3Start = 14 * 60 + 42;
  EXPECT_LT(message_got_at(r, "msg1"), kGuard3Start);
  for (const char* id : {"guard2", "guard3"}) EXPECT_EQ(task(r, id)["on_time"], true) << id;
  for (const char* id : {"msg1", "msg2", "msg3"}) EXPECT_EQ(task(r, id)["status"], "completed") << id;
  // Planner off ends at 22:30; at 0.4 m/s the planner ended at 24:47.
  EXPECT_LT(r.summary["sim_time_s"].get<double>(), 22 * 60 + 30.0);
}

TEST(TooManyTasks, TheLowerPriorityGuardIsSetAsideThenEndsWhenItsPeriodBeginsAway) {
  const RunFiles r = run("planner/too_many_tasks.yaml");
  const auto set_aside = events_named(r, "goal_suspended");
  ASSERT_EQ(set_aside.size(), 1U);
  EXPECT_EQ(set_aside[0]["goal"], "guard2");
  EXPECT_EQ(set_aside[0]["summary"],
            "goal guard2 set aside: it cannot be met together with guard1 even at the robot's top speed");
  EXPECT_EQ(set_aside[0]["t"], 6.0);
  // Plan discourages it, saying why, so that Select Task leaves it alone.
  bool discouraged = false;
  for (const auto& e : events_named(r, "recommendation"))
    if (e.value("by", "") == "Plan" && e.value("value", 0) == -1 &&
        e.value("reason", "").starts_with("set aside by the planner: it cannot be met together with guard1"))
      discouraged = true;
  EXPECT_TRUE(discouraged);
  // It stays a goal until its period begins with the robot away (at 3:30).
  const auto cancelled = events_named(r, "goal_cancelled");
  ASSERT_EQ(cancelled.size(), 1U);
  EXPECT_EQ(cancelled[0]["goal"], "guard2");
  EXPECT_EQ(cancelled[0]["t"], 210.0);
  EXPECT_EQ(cancelled[0]["summary"],
            "goal guard2 cancelled: it can no longer be met: its period began with the robot away while it was set "
            "aside");
  // Not cancelled: left to the others below the plan, it ends when its
  // period does, the robot busy with guard1 and msg1 until then.
  EXPECT_EQ(task(r, "guard2")["status"], "failed");
  int guard2 = -1;
  for (const auto& e : events_named(r, "task_added"))
    if (e["params"].value("request", "") == "guard2") guard2 = e["task"].get<int>();
  ASSERT_GE(guard2, 0);
  // Given up, it stays discouraged below the plan: nothing of Plan's takes
  // it up again while the plan runs.
  int plans_recommendations = 0;
  for (const auto& e : events_named(r, "recommendation"))
    if (e.value("by", "") == "Plan" && e.value("task", -1) == guard2) {
      ++plans_recommendations;
      EXPECT_EQ(e["value"], -1) << e.dump();
    }
  EXPECT_EQ(plans_recommendations, 1);
  EXPECT_EQ(task(r, "guard1")["status"], "completed");
  EXPECT_EQ(task(r, "guard1")["on_time"], true);
  EXPECT_EQ(task(r, "msg1")["status"], "completed");
}

TEST(BatteryMidPlan, ChargingComesFirstThenThePlanResumes) {
  const RunFiles r = run("planner/battery_mid_plan.yaml");
  double recharge_added = -1.0;
  double recharge_done = -1.0;
  for (const auto& e : events_of(r.dir)) {
    if (e.value("type", std::string{}) != "Recharge") continue;
    if (e["event"] == "task_added") recharge_added = e["t"];
    if (e["event"] == "task_status" && e["status"] == "succeeded") recharge_done = e["t"];
  }
  ASSERT_GT(recharge_added, 0.0);
  ASSERT_GT(recharge_done, recharge_added);
  // The plan was under way before, stood back while charging, and resumed.
  const auto journeys = plan_journeys(r);
  EXPECT_TRUE(std::ranges::any_of(journeys, [&](const auto& j) { return j.first < recharge_added; }));
  EXPECT_TRUE(std::ranges::none_of(
      journeys, [&](const auto& j) { return j.first > recharge_added + 1.0 && j.first < recharge_done; }));
  EXPECT_TRUE(std::ranges::any_of(journeys, [&](const auto& j) { return j.first >= recharge_done; }));
  bool resumed = false;
  for (const auto& e : events_named(r, "planner_call"))
    resumed =
        resumed || (e["t"].get<double>() >= recharge_done && e["summary"].get<std::string>().starts_with("charged"));
  EXPECT_TRUE(resumed);
  EXPECT_EQ(task(r, "msg1")["status"], "completed");
  EXPECT_EQ(task(r, "msg2")["status"], "completed");
}

// What the decision-quality issue found, each as a scenario: the planner's
// state is where the robot is, a plan that makes no progress stands back,
// goals are dropped only when they cannot be met.
TEST(RequestOnTheWay, PlansBeginWhereTheRobotIsAndEverythingIsDone) {
  const RunFiles r = run("planner/request_on_the_way.yaml");
  for (const char* id : {"msg1", "guard1", "msg2"}) EXPECT_EQ(task(r, id)["status"], "completed") << id;
  EXPECT_EQ(task(r, "guard1")["on_time"], true);
  EXPECT_LT(r.summary["longest_standstill_s"].get<double>(), 60.0);
  EXPECT_TRUE(events_named(r, "goal_cancelled").empty());
}

TEST(OverlappingGuards, BothAreKeptAtTheirPlaceAndNothingIsCancelled) {
  const RunFiles r = run("planner/overlapping_guards.yaml");
  EXPECT_EQ(task(r, "guard1")["on_time"], true);
  EXPECT_EQ(task(r, "guard2")["on_time"], true);
  EXPECT_EQ(task(r, "msg1")["status"], "completed");
  EXPECT_TRUE(events_named(r, "goal_cancelled").empty());
  const auto calls = events_named(r, "planner_call");
  ASSERT_FALSE(calls.empty()) << "the planner was called";
  for (const auto& e : calls)
    EXPECT_THAT(e["summary"].get<std::string>(), ::testing::Not(HasSubstr("no plan"))) << e.dump();
}

TEST(CancelledWhileCarrying, TheOtherTasksAreStillPlannedAndDone) {
  const RunFiles r = run("planner/cancelled_while_carrying.yaml");
  EXPECT_EQ(task(r, "msg1")["status"], "cancelled");
  EXPECT_EQ(task(r, "msg2")["status"], "completed");
  EXPECT_EQ(task(r, "guard1")["on_time"], true);
  EXPECT_TRUE(events_named(r, "goal_cancelled").empty()) << "the planner itself cancels nothing";
}

TEST(StalledPlan, PlanStandsBackSelectTaskDrivesAndEveryTaskIsDone) {
  const RunFiles r = run("planner/stalled_plan.yaml");
  const auto stalled = events_named(r, "plan_stalled");
  ASSERT_FALSE(stalled.empty());
  EXPECT_THAT(stalled[0]["summary"].get<std::string>(), HasSubstr(" p3) failed"));
  const double when = stalled[0]["t"].get<double>();
  // Standing back, Plan recommends nothing until the message at p3 is got.
  const double got = message_got_at(r, "msg1");
  EXPECT_GT(got, 8 * 60.0) << "behind the door until 8:00";
  for (const auto& [t, where] : plan_journeys(r)) EXPECT_TRUE(t < when || t >= got) << where << " at " << t;
  EXPECT_EQ(task(r, "msg1")["status"], "completed");
  EXPECT_EQ(task(r, "msg2")["status"], "completed");
  EXPECT_TRUE(events_named(r, "goal_cancelled").empty());
}

// The same interface, an external process: MBA's own `mba plan`, called as
// any PDDL planner would be.
TEST(ExternalPlanner, DrivesTrial2AsTheBuiltinOneDoes) {
  const RunFiles r = run_with_planner(
      "aaai/trial2.yaml", "trial2_external",
      {{"engine", "external"}, {"command", std::string(MBA_CLI) + " plan {domain} {problem} --timeout 5"}});
  EXPECT_EQ(task(r, "guard1")["on_time"], true);
  const double got = message_got_at(r, "msg1");
  EXPECT_GT(got, 150.0);
  EXPECT_LT(got, 4 * 60 + 19.0);
  EXPECT_EQ(task(r, "msg1")["status"], "completed");
  EXPECT_EQ(r.summary["planner"]["failures"], 0);
}

// A planner that cannot run: the robot goes on with Select Task alone.
TEST(ExternalPlanner, WhenItFailsSelectTaskCarriesOn) {
  const RunFiles r = run_with_planner("aaai/trial2.yaml", "trial2_broken",
                                      {{"engine", "external"}, {"command", "/nonexistent/planner {domain} {problem}"}});
  EXPECT_EQ(task(r, "guard1")["status"], "completed");
  EXPECT_EQ(task(r, "msg1")["status"], "completed");
  EXPECT_GT(r.summary["planner"]["failures"].get<int>(), 0);
  const auto calls = events_named(r, "planner_call");
  ASSERT_FALSE(calls.empty());
  EXPECT_THAT(calls[0]["summary"].get<std::string>(), HasSubstr("command not found"));
  const auto added = events_named(r, "task_added");
  ASSERT_FALSE(added.empty());
  for (const auto& e : added) EXPECT_NE(e["source"], "Plan") << e.dump();
}

// OPTIC and POPF themselves, where installed, as the scenario's planner:
// trial 2 ends as with the built-in planner (both tasks done, the Guard on
// time, the delivery after it). Their first plans put the Guard before the
// message at p3, so the delivery comes later than the built-in planner's.
class PeerPlannerRun : public ::testing::TestWithParam<test::PeerPlanner> {};

TEST_P(PeerPlannerRun, DrivesTrial2ToTheBuiltinOnesOutcome) {
  const test::PeerPlanner peer = GetParam();
  const auto binary = test::find_peer(peer);
  if (!binary) GTEST_SKIP() << test::peer_missing(peer);
  const RunFiles r = run_with_planner("aaai/trial2.yaml", std::string{"trial2_"} + peer.preset,
                                      {{"engine", peer.preset}, {"command", test::peer_command(peer, *binary)}});
  const RunFiles builtin = run_with_planner("aaai/trial2.yaml", "trial2_builtin_beside_peers", {});
  for (const char* id : {"guard1", "msg1"}) {
    EXPECT_EQ(task(r, id)["status"], task(builtin, id)["status"]) << id;
    EXPECT_EQ(task(r, id)["on_time"], task(builtin, id)["on_time"]) << id;
  }
  EXPECT_EQ(task(r, "guard1")["on_time"], true);
  EXPECT_GT(task(r, "msg1")["completed_at_s"].get<double>(), task(r, "guard1")["completed_at_s"].get<double>());
  EXPECT_EQ(r.summary["planner"]["failures"], 0) << "every plan valid with the planner's 1 ms separation";
  EXPECT_GT(r.summary["planner"]["calls"].get<int>(), 0);
}

INSTANTIATE_TEST_SUITE_P(Installed, PeerPlannerRun, ::testing::Values(test::kOptic, test::kPopf), test::PeerName{});

}  // namespace
}  // namespace mba
