#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "evaluation/run_tally.hpp"
#include "evaluation/targets.hpp"

namespace mba::evaluation {
namespace {

nlohmann::json task(const std::string& id, const std::string& type, const std::string& status, nlohmann::json on_time,
                    double completed) {
  return {{"id", id},
          {"type", type},
          {"status", status},
          {"on_time", on_time},
          {"completed_at_s", completed},
          {"deadline", on_time.is_boolean() || type == "Register"}};
}

nlohmann::json summary(nlohmann::json tasks, double lowest_battery = 0.9) {
  return {{"tasks", std::move(tasks)},
          {"collisions", 0},
          {"planner", {{"calls", 3}, {"cpu_s", 0.3}, {"longest_call_s", 0.2}}},
          {"distance_m", 100.0},
          {"sim_time_s", 600.0},
          {"wall_time_s", 1.0},
          {"lowest_battery", lowest_battery},
          {"recharges", 1}};
}

TEST(RunTally, AGuardKeptLateIsNotDoneAndADeskIsADeadline) {
  const RunTally t = tally_run(summary(
      {task("g1", "Guard", "completed", true, 300), task("g2", "Guard", "completed", false, 500),
       task("k", "Register", "completed", nullptr, 200), task("m1", "Deliver-Message", "completed", nullptr, 450),
       task("m2", "Deliver-Message", "pending", nullptr, 0)}));
  EXPECT_EQ(t.guards_total, 2);
  EXPECT_EQ(t.guards_kept, 1);
  EXPECT_EQ(t.tasks_total, 5);
  EXPECT_EQ(t.tasks_done, 3) << "g1, the desk, m1: g2 was late";
  EXPECT_EQ(t.deadlines_total, 3);
  EXPECT_EQ(t.deadlines_kept, 2);
  EXPECT_DOUBLE_EQ(t.last_done_s, 500.0) << "when the last completed task ended, late or not";
  EXPECT_DOUBLE_EQ(t.lowest_battery, 0.9);
  EXPECT_EQ(t.recharges, 1);
  EXPECT_DOUBLE_EQ(t.planner_longest_call_s, 0.2);
  // A summary that does not say which tasks have deadlines: the timed ones.
  auto unsaid = task("k", "Register", "completed", nullptr, 200);
  unsaid.erase("deadline");
  EXPECT_EQ(tally_run(summary({unsaid})).deadlines_total, 0);
  // A request a later request cancels is not judged.
  EXPECT_EQ(tally_run(summary({task("g1", "Guard", "cancelled", false, 0)}), {"g1"}).tasks_total, 0);
}

CaseResult case_of(const std::string& name, RunTally on, RunTally off) {
  CaseResult r;
  r.scenario.name = name;
  r.on = on;
  r.off = off;
  return r;
}

RunTally ran(int deadlines, int tasks, double last_done, double lowest_battery = 0.9) {
  RunTally t;
  t.guards_kept = t.guards_total = t.deadlines_kept = t.deadlines_total = deadlines;
  t.tasks_done = t.tasks_total = tasks;
  t.last_done_s = last_done;
  t.lowest_battery = lowest_battery;
  return t;
}

TEST(Targets, LaterWithAsMuchDoneIsWorseAndMoreDoneMayTakeLonger) {
  // As many kept and done, 10 % later: not worse; 11 % later: worse.
  EXPECT_FALSE(is_worse(case_of("a", ran(2, 5, 1100), ran(2, 5, 1000))));
  EXPECT_TRUE(is_later(case_of("b", ran(2, 5, 1110), ran(2, 5, 1000))));
  EXPECT_TRUE(is_worse(case_of("b", ran(2, 5, 1110), ran(2, 5, 1000))));
  // One more task done, later: not worse.
  EXPECT_FALSE(is_worse(case_of("c", ran(2, 6, 1500), ran(2, 5, 1000))));
  // A deadline fewer, sooner: worse.
  EXPECT_TRUE(is_worse(case_of("d", ran(1, 5, 800), ran(2, 5, 1000))));
}

TEST(Targets, EachViolationNamesItsScenario) {
  const std::vector<CaseResult> results{case_of("fine", ran(2, 5, 900), ran(1, 4, 1000)),
                                        case_of("late", ran(2, 5, 1200), ran(2, 5, 1000)),
                                        case_of("flat", ran(2, 5, 900, 0.02), ran(2, 5, 1000))};
  const Verdict v = check_targets(results);
  EXPECT_FALSE(v.met());
  std::vector<std::string> named;
  for (const auto& violation : v.violations) named.push_back(violation.scenario + ": " + violation.what);
  EXPECT_EQ(named, (std::vector<std::string>{"late: as many Guards, but done more than 10 % later with the planner",
                                             "flat: the battery ran down with the planner"}));
  EXPECT_EQ(totals_of(results).worse, 1);
}

// Survive taking the robot from a plan to recharge means the plan let the
// battery down: a target of its own, whatever else the run did.
TEST(Targets, APlanSurvivePreemptsMissesTheBatteryTarget) {
  nlohmann::json s = summary({task("g1", "Guard", "completed", true, 300)});
  s["planner"]["preempted"] = 2;
  EXPECT_EQ(tally_run(s).preempted, 2);
  RunTally preempted = ran(2, 5, 900);
  preempted.preempted = 1;
  const Verdict v = check_targets(
      {case_of("fine", ran(2, 5, 900), ran(2, 5, 1000)), case_of("preempted", preempted, ran(2, 5, 1000))});
  ASSERT_EQ(v.violations.size(), 1U);
  EXPECT_EQ(v.violations[0].scenario, "preempted");
  EXPECT_EQ(v.violations[0].what, "Survive had to take the robot away from a plan to recharge");
  const auto target =
      std::ranges::find(v.targets, std::string{"no plan lets the battery down to Survive's threshold"}, &Target::name);
  ASSERT_NE(target, v.targets.end());
  EXPECT_FALSE(target->met);
  EXPECT_EQ(totals_of({case_of("preempted", preempted, ran(2, 5, 1000))}).on.preempted, 1);
}

}  // namespace
}  // namespace mba::evaluation
