#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "application/paper_application.hpp"
#include "fake_planner.hpp"
#include "paper_problems/robot_optimum.hpp"
#include "paper_problems/robot_problem.hpp"
#include "pddl/parser.hpp"
#include "reactive/reactive_engine.hpp"

namespace mba::reactive {
namespace {

using testing::FakePlanner;
using testing::has;
using ::testing::HasSubstr;

// A line of three places, 10 m apart, and a robot at 1 m/s:
// p1 -10- p2 -10- p3 (p1 to p3: 20 m).
paper::RobotWorld line_world() { return {{"p1", "p2", "p3"}, {{0, 10, 20}, {10, 0, 10}, {20, 10, 0}}, 1.0, 2.0}; }

Goal delivery(const std::string& id, const std::string& from, const std::string& to, double priority = 1) {
  Goal g = paper::goals_of(line_world(), {"p1", 0.0}, {{paper::DeliveryGoal{id, from, to}}, {}}).front();
  g.priority = priority;
  return g;
}

// Guarding from `start` for `duration`; the robot may take up position 5 s early.
Goal guard(const std::string& id, const std::string& place, double start, double duration, double priority = 10) {
  Goal g = paper::goals_of(line_world(), {"p1", 0.0},
                           {{}, {paper::GuardGoal{id, place, start - 5, duration, start + duration}}})
               .front();
  g.priority = priority;
  return g;
}

State at(const std::string& place, double time, std::optional<double> top_speed = {}) {
  return paper::state_of(line_world(), paper::RobotNow{place, time}, top_speed);
}

// An action as the tests name it: "goto p2", "get-message m1 at p2".
std::string short_name(const PlannedAction& a) {
  const auto& s = a.step;
  if (s.action == "goto") return "goto " + s.args.back();
  return s.action + " " + s.args[1] + " at " + s.args.back();
}

class EngineTest : public ::testing::Test {
 protected:
  // Event by event, one planner call each: no anytime improvement (tested apart).
  explicit EngineTest(EngineOptions options = {.anytime = false}) : engine_(domain_, fake_, options) {}

  std::string current() const { return engine_.current() == nullptr ? "none" : short_name(*engine_.current()); }
  std::vector<std::string> notices_of(const std::string& kind) {
    std::vector<std::string> out;
    for (const auto& n : engine_.take_notices())
      if (n.kind == kind) out.push_back(n.text);
    return out;
  }

  pddl::Domain domain_ = pddl::parse_domain(app::paper_domain_text(), "domain.pddl");
  FakePlanner fake_;
  ReactiveEngine engine_;
};

TEST_F(EngineTest, NewGoalPlansAndTheResultArrivesAfterTheLatency) {
  engine_.new_goal(delivery("m1", "p2", "p3"), at("p1", 0));
  EXPECT_EQ(fake_.calls, 1);
  EXPECT_TRUE(engine_.planning());
  engine_.tick(at("p1", 0.5));
  EXPECT_EQ(current(), "none") << "the planner's latency is 1 s";
  engine_.tick(at("p1", 1.0));
  EXPECT_FALSE(engine_.planning());
  EXPECT_EQ(current(), "goto p2");
  ASSERT_EQ(engine_.plan().size(), 4U);
  EXPECT_DOUBLE_EQ(engine_.plan()[0].start, 0.0) << "in the times of the state it was made from";
  EXPECT_EQ(engine_.plan()[0].goal, "m1") << "a goto serves the goal of what follows it";
  EXPECT_THAT(notices_of("planner_call"), ::testing::ElementsAre(HasSubstr("new goal m1: 4 steps for m1")));
}

TEST_F(EngineTest, ANewerEventCancelsACallStillRunning) {
  engine_.new_goal(delivery("m1", "p2", "p3"), at("p1", 0));
  engine_.new_goal(delivery("m2", "p3", "p1"), at("p1", 0.5));
  EXPECT_EQ(fake_.calls, 2);
  engine_.tick(at("p1", 1.0));
  EXPECT_EQ(current(), "none") << "the first call's result is dropped";
  engine_.tick(at("p1", 1.5));
  EXPECT_EQ(current(), "goto p2");
  EXPECT_EQ(engine_.plan().size(), 7U) << "the plan is for both goals";
  EXPECT_EQ(notices_of("planner_call").size(), 1U);
}

TEST_F(EngineTest, ActionCompletedAdvancesWithoutPlanning) {
  engine_.new_goal(delivery("m1", "p2", "p3"), at("p1", 0));
  engine_.tick(at("p1", 1));
  engine_.action_completed(at("p2", 11));
  EXPECT_EQ(current(), "get-message m1 at p2");
  engine_.action_completed(at("p2", 13));
  EXPECT_EQ(current(), "goto p3");
  EXPECT_EQ(fake_.calls, 1);
  engine_.action_completed(at("p3", 23));
  engine_.action_completed(at("p3", 25));
  EXPECT_EQ(current(), "none") << "the plan is done";
}

TEST_F(EngineTest, CancelledGoalReplansForTheRest) {
  engine_.new_goal(delivery("m1", "p2", "p3"), at("p1", 0));
  engine_.new_goal(delivery("m2", "p1", "p2"), at("p1", 0));
  engine_.tick(at("p1", 1));
  engine_.cancelled_goal("m2", at("p1", 2));
  EXPECT_EQ(fake_.calls, 3);
  EXPECT_FALSE(has(fake_.asked.back(), "m2"));
  engine_.tick(at("p1", 3));
  EXPECT_EQ(engine_.plan().size(), 4U);
  EXPECT_EQ(current(), "goto p2");
}

TEST_F(EngineTest, ActionFailedReplansAndDropsItsGuardWhenNoPlanExists) {
  engine_.new_goal(guard("g1", "p2", 15, 20), at("p1", 0));
  engine_.new_goal(delivery("m2", "p3", "p1"), at("p1", 0));
  engine_.tick(at("p1", 1));
  ASSERT_EQ(current(), "goto p2");
  ASSERT_EQ(engine_.current()->goal, "g1");
  // From now on, g1 cannot be planned for.
  fake_.refuse = [](const std::vector<std::string>& objects) { return has(objects, "g1"); };
  engine_.take_notices();
  engine_.action_failed(at("p1", 5));
  engine_.tick(at("p1", 6));
  EXPECT_THAT(notices_of("goal_suspended"),
              ::testing::ElementsAre("goal g1 set aside: its action failed and no plan meets it with the others now"));
  // Set aside, not cancelled: it is still a goal, and the next call looks again.
  ASSERT_EQ(engine_.goals().size(), 2U);
  EXPECT_TRUE(engine_.suspended().contains("g1"));
  EXPECT_EQ(current(), "goto p3");
  engine_.replan("a look again", at("p1", 7));
  engine_.tick(at("p1", 8));
  EXPECT_THAT(notices_of("goal_cancelled"),
              ::testing::ElementsAre("goal g1 cancelled: it can no longer be met: no plan reaches it, even alone"));
  ASSERT_EQ(engine_.goals().size(), 1U);
  EXPECT_EQ(engine_.goals()[0].id, "m2");
  EXPECT_TRUE(engine_.suspended().empty());
}

TEST_F(EngineTest, ADeliveryIsNeverDroppedAndNoPlanForOneIsReportedNotCancelled) {
  engine_.new_goal(delivery("m1", "p2", "p3"), at("p1", 0));
  engine_.new_goal(guard("g1", "p3", 100, 20), at("p1", 0));
  engine_.tick(at("p1", 1));
  ASSERT_EQ(current(), "goto p2");
  // Whatever the reason, no plan delivers m1 any more.
  fake_.refuse = [](const std::vector<std::string>& objects) { return has(objects, "m1"); };
  engine_.take_notices();
  engine_.action_failed(at("p1", 5));
  engine_.tick(at("p1", 6));
  const auto notices = engine_.take_notices();
  for (const auto& n : notices) EXPECT_NE(n.kind, "goal_cancelled") << n.text;
  const auto stuck = std::ranges::find(notices, std::string{"planner_stuck"}, &EngineNotice::kind);
  ASSERT_NE(stuck, notices.end());
  EXPECT_THAT(stuck->text, HasSubstr("no plan for m1, which have no deadline"));
  EXPECT_EQ(engine_.goals().size(), 2U) << "nothing is cancelled";
  EXPECT_EQ(current(), "none") << "the plan is dropped: Select Task drives";
  EXPECT_TRUE(engine_.stalled());
  // The next event plans again.
  fake_.refuse = nullptr;
  engine_.new_goal(delivery("m2", "p3", "p1"), at("p1", 10));
  engine_.tick(at("p1", 11));
  EXPECT_FALSE(engine_.stalled());
  EXPECT_NE(current(), "none");
}

TEST_F(EngineTest, AGuardIsGivenUpOnlyWhenNotEvenTheTopSpeedReachesIt) {
  // 20 m to p3 at 1 m/s is 20 s: a Guard at 15 s is out of reach at the
  // average speed, within it at 2 m/s (10 s); one at 8 s is not.
  ReactiveEngine engine(domain_, fake_, {.anytime = false});
  engine.new_goal(guard("g1", "p3", 15, 20), at("p1", 0, 2.0));  // must begin by 15 s
  engine.new_goal(guard("g2", "p3", 200, 20), at("p1", 0, 2.0));
  engine.tick(at("p1", 1, 2.0));
  ASSERT_NE(engine.current(), nullptr);
  EXPECT_EQ(engine.goals().size(), 2U);
  ReactiveEngine late(domain_, fake_, {.anytime = false});
  late.new_goal(guard("g3", "p3", 8, 20), at("p1", 0, 2.0));  // must begin by 8 s: 10 s away at best
  late.tick(at("p1", 1, 2.0));
  std::vector<std::string> cancelled;
  for (const auto& n : late.take_notices())
    if (n.kind == "goal_cancelled") cancelled.push_back(n.text);
  EXPECT_THAT(cancelled, ::testing::ElementsAre("goal g3 cancelled: it can no longer be met: no plan reaches it, "
                                                "even alone and at the robot's top speed"));
}

TEST_F(EngineTest, TheSameActionMissedTwiceStallsThePlanUntilTheNextEvent) {
  engine_.new_goal(delivery("m1", "p2", "p3"), at("p1", 0));
  engine_.tick(at("p1", 1));
  ASSERT_EQ(current(), "goto p2");
  engine_.action_failed(at("p1", 5));
  engine_.tick(at("p1", 6));
  EXPECT_EQ(current(), "goto p2") << "the first failure replans: the same plan";
  EXPECT_FALSE(engine_.stalled());
  engine_.take_notices();
  engine_.action_failed(at("p1", 9));
  EXPECT_TRUE(engine_.stalled());
  EXPECT_EQ(current(), "none");
  EXPECT_THAT(notices_of("plan_stalled"), ::testing::ElementsAre(HasSubstr("(goto r p1 p2) failed 2 times in a row")));
  const int calls = fake_.calls;
  engine_.tick(at("p1", 200));
  EXPECT_EQ(fake_.calls, calls) << "stalled, it does not plan by itself";
  engine_.replan("a message changed hands", at("p1", 201));
  engine_.tick(at("p1", 202));
  EXPECT_EQ(current(), "goto p2");
}

TEST_F(EngineTest, ActionFailedReplansAndKeepsItsGoalWhenAPlanExists) {
  engine_.new_goal(delivery("m1", "p2", "p3"), at("p1", 0));
  engine_.tick(at("p1", 1));
  engine_.action_failed(at("p1", 5));
  EXPECT_EQ(fake_.calls, 2);
  engine_.tick(at("p1", 6));
  EXPECT_EQ(current(), "goto p2");
  EXPECT_EQ(engine_.goals().size(), 1U);
}

TEST_F(EngineTest, SensedDataReplansOnlyWhenTheProjectionFails) {
  // A Guard at p3 from 30 s: going now (20 s) is in time.
  engine_.new_goal(guard("g1", "p3", 30, 20), at("p1", 0));
  engine_.tick(at("p1", 1));
  ASSERT_EQ(current(), "goto p3");
  engine_.sensed(at("p1", 5), at("p3", 21));  // arrives at 21 s: fine
  EXPECT_EQ(fake_.calls, 1);
  engine_.sensed(at("p2", 20), at("p3", 28));  // arrives at 28 s: still fine
  EXPECT_EQ(fake_.calls, 1);
  engine_.sensed(at("p2", 25), at("p3", 35));  // arrives at 35 s, after the Guard must begin
  EXPECT_EQ(fake_.calls, 2);
  EXPECT_THAT(notices_of("plan_invalid"), ::testing::SizeIs(1));
}

TEST_F(EngineTest, AnActionTakenUpBeforeItsPlannedStartIsTimedFromThatStart) {
  // Already at p1 for a Guard there from 100 s (position from 95 s): the
  // guard action is current from 1 s, planned from 95 s to 115 s.
  engine_.new_goal(guard("g1", "p1", 100, 20), at("p1", 0));
  engine_.tick(at("p1", 1));
  ASSERT_EQ(current(), "guard g1 at p1");
  ASSERT_NEAR(engine_.current()->start, 95.0, 0.1);
  // Allowed 1.5 x 20 + 15 s = 45 s from 95 s, not from 1 s: the wait was planned.
  engine_.take_notices();
  engine_.tick(at("p1", 139));
  EXPECT_EQ(fake_.calls, 1);
  EXPECT_THAT(notices_of("planner_call"), ::testing::IsEmpty());
  engine_.tick(at("p1", 141));
  EXPECT_EQ(fake_.calls, 2);
}

TEST_F(EngineTest, ActionTimedOutReplansAndDropsItsGoalWhenNoPlanExists) {
  // A Guard at p3 from 22 s: only going there at once (20 s) is in time;
  // a delivery from p2 to p1 after it.
  engine_.new_goal(guard("g1", "p3", 22, 20), at("p1", 0));
  engine_.new_goal(delivery("m1", "p2", "p1", 1), at("p1", 0));
  engine_.tick(at("p1", 1));
  ASSERT_EQ(current(), "goto p3");
  const PlannedAction first = *engine_.current();
  EXPECT_EQ(first.goal, "g1");
  // Planned 20 s; allowed 1.5 x 20 + 15 s = 45 s: no timeout at 40 s.
  engine_.tick(at("p1", first.start + 40));
  EXPECT_EQ(fake_.calls, 2);
  // At 50 s, a timeout; the Guard is out of reach now.
  fake_.refuse = [](const std::vector<std::string>& objects) { return has(objects, "g1"); };
  engine_.take_notices();
  engine_.tick(at("p1", first.start + 50));
  EXPECT_EQ(fake_.calls, 4) << "all goals, then without the timed-out action's goal";
  engine_.tick(at("p1", first.start + 51));
  const auto notices = engine_.take_notices();
  const auto call = std::ranges::find(notices, std::string{"planner_call"}, &EngineNotice::kind);
  ASSERT_NE(call, notices.end());
  EXPECT_THAT(call->text, HasSubstr("action (goto r p1 p3) timed out ("));
  EXPECT_EQ(engine_.suspended().at("g1"), "its action timed out and no plan meets it with the others now");
  EXPECT_EQ(engine_.goals().size(), 2U);
  EXPECT_EQ(current(), "goto p2");
}

TEST_F(EngineTest, KeepsTheMostValuableGoalsThatCanBeMet) {
  // Three goals; the planner finds no plan with both Guards (they clash).
  fake_.refuse = [](const std::vector<std::string>& objects) { return has(objects, "g1") && has(objects, "g2"); };
  engine_.new_goal(guard("g1", "p1", 100, 50, 20), at("p2", 0));
  engine_.new_goal(guard("g2", "p3", 110, 50, 10), at("p2", 0));
  engine_.new_goal(delivery("m1", "p2", "p3"), at("p2", 0));
  engine_.tick(at("p2", 1));
  const auto notices = engine_.take_notices();
  std::vector<std::string> set_aside;
  for (const auto& n : notices) {
    EXPECT_NE(n.kind, "goal_cancelled") << n.text;
    if (n.kind == "goal_suspended") set_aside.push_back(n.text);
  }
  // The delivery does not count against the Guards: it goes around them.
  EXPECT_THAT(set_aside, ::testing::ElementsAre("goal g2 set aside: it cannot be met together with g1"));
  ASSERT_EQ(engine_.goals().size(), 3U);
  EXPECT_NE(current(), "none");
}

TEST_F(EngineTest, AmongEqualChoicesTheGuardsThatFreeTheRobotSoonestAreKept) {
  // Two Guards of equal value whose periods clash: the one requested first
  // ends later. Keeping the one that ends first leaves room for what comes.
  fake_.refuse = [](const std::vector<std::string>& objects) { return has(objects, "g1") && has(objects, "g2"); };
  engine_.new_goal(guard("g1", "p1", 100, 200), at("p2", 0));
  engine_.new_goal(guard("g2", "p3", 120, 60), at("p2", 0));
  engine_.tick(at("p2", 1));
  EXPECT_THAT(notices_of("goal_suspended"),
              ::testing::ElementsAre("goal g1 set aside: it cannot be met together with g2"));
}

TEST_F(EngineTest, AGoalSetAsideComesBackWhenALaterRequestMakesItFit) {
  // g1 came first; g2 clashes with it and is set aside. Then g3 comes,
  // which clashes with g1 but fits with g2: two Guards beat one, so g1 is
  // set aside and g2 taken up again. The choice made at one moment is not final.
  fake_.refuse = [](const std::vector<std::string>& o) {
    return (has(o, "g1") && has(o, "g2")) || (has(o, "g1") && has(o, "g3"));
  };
  engine_.new_goal(guard("g1", "p1", 100, 100), at("p2", 0));  // ends first: kept
  engine_.new_goal(guard("g2", "p3", 150, 100), at("p2", 0));
  engine_.tick(at("p2", 1));
  EXPECT_THAT(notices_of("goal_suspended"), ::testing::ElementsAre(HasSubstr("goal g2 set aside")));
  engine_.new_goal(guard("g3", "p3", 260, 60), at("p2", 10));
  engine_.tick(at("p2", 11));
  const auto notices = engine_.take_notices();
  std::vector<std::string> changes;
  for (const auto& n : notices)
    if (n.kind == "goal_suspended" || n.kind == "goal_resumed" || n.kind == "goal_cancelled") changes.push_back(n.text);
  EXPECT_THAT(changes, ::testing::ElementsAre("goal g1 set aside: it cannot be met together with g2, g3",
                                              "goal g2 taken up again: a plan meets it now"));
  EXPECT_EQ(engine_.goals().size(), 3U);
  EXPECT_EQ(engine_.suspended().size(), 1U);
  EXPECT_EQ(engine_.current()->goal, "g2");
}

TEST_F(EngineTest, ADeliveryNeverForcesAGuardOut) {
  // No plan meets m1 and the Guard together yet: the Guard is kept, and
  // the delivery waits for a later call.
  fake_.refuse = [](const std::vector<std::string>& o) { return has(o, "m1") && has(o, "g1"); };
  engine_.new_goal(guard("g1", "p3", 100, 50), at("p1", 0));
  engine_.new_goal(delivery("m1", "p2", "p1"), at("p1", 0));
  engine_.tick(at("p1", 1));
  const auto notices = engine_.take_notices();
  for (const auto& n : notices) {
    EXPECT_NE(n.kind, "goal_suspended") << n.text;
    EXPECT_NE(n.kind, "goal_cancelled") << n.text;
  }
  EXPECT_TRUE(engine_.suspended().empty());
  ASSERT_NE(engine_.current(), nullptr);
  EXPECT_EQ(engine_.current()->goal, "g1");
  EXPECT_THAT(notices.front().text, HasSubstr("m1 wait: no plan fits them in yet"));
}

TEST_F(EngineTest, ACombinedGoalIsKeptAsOneOfItsMembersWhenTheWholeDoesNotFit) {
  // Two Guards at p3 whose periods overlap, combined into one stay over
  // 100-260 s; a third at p1 from 200 s. The whole clashes with it, the
  // first member (100-160 s) does not.
  Goal both = guard("g1-g2", "p3", 100, 160);
  both.members = {guard("g1", "p3", 100, 60), guard("g2", "p3", 150, 110)};
  fake_.refuse = [](const std::vector<std::string>& o) { return has(o, "g3") && (has(o, "g1-g2") || has(o, "g2")); };
  engine_.new_goal(both, at("p2", 0));
  engine_.new_goal(guard("g3", "p1", 200, 60, 15), at("p2", 0));  // worth more than either member
  engine_.tick(at("p2", 1));
  EXPECT_THAT(notices_of("goal_suspended"),
              ::testing::ElementsAre("goal g2 set aside: it cannot be met together with g1, g3"));
  ASSERT_NE(engine_.current(), nullptr);
  EXPECT_EQ(engine_.current()->goal, "g1") << "the member, not the whole, is what the plan serves";
  // Without the third Guard, the whole is kept: its member set aside comes back.
  engine_.cancelled_goal("g3", at("p2", 5));
  engine_.tick(at("p2", 6));
  EXPECT_THAT(notices_of("goal_resumed"), ::testing::ElementsAre("goal g2 taken up again: a plan meets it now"));
  EXPECT_EQ(engine_.current()->goal, "g1-g2");
}

TEST_F(EngineTest, AGoalSetAsideEndsWhenItsWindowCloses) {
  fake_.refuse = [](const std::vector<std::string>& o) { return has(o, "g1") && has(o, "g2"); };
  engine_.new_goal(guard("g1", "p1", 100, 200), at("p2", 0));
  engine_.new_goal(guard("g2", "p3", 120, 60), at("p2", 0));
  engine_.tick(at("p2", 1));
  ASSERT_TRUE(engine_.suspended().contains("g1"));
  engine_.take_notices();
  engine_.tick(at("p2", 299));
  EXPECT_TRUE(notices_of("goal_cancelled").empty());
  engine_.tick(at("p2", 301));
  EXPECT_THAT(notices_of("goal_cancelled"),
              ::testing::ElementsAre("goal g1 cancelled: it can no longer be met: its window closed while it was set "
                                     "aside"));
  EXPECT_EQ(engine_.goals().size(), 1U);
}

TEST_F(EngineTest, APlannerThatFailsLeavesNoPlanAndDropsNothing) {
  fake_.broken = true;
  engine_.new_goal(delivery("m1", "p2", "p3"), at("p1", 0));
  engine_.tick(at("p1", 1));
  EXPECT_EQ(current(), "none");
  EXPECT_EQ(engine_.goals().size(), 1U);
  EXPECT_THAT(notices_of("planner_call"), ::testing::ElementsAre(HasSubstr("the fake is broken")));
  EXPECT_EQ(engine_.failures(), 1);
}

TEST_F(EngineTest, ClearForgetsEverything) {
  engine_.new_goal(delivery("m1", "p2", "p3"), at("p1", 0));
  engine_.clear();
  engine_.tick(at("p1", 5));
  EXPECT_EQ(current(), "none");
  EXPECT_TRUE(engine_.goals().empty());
}

class MeasuredLatency : public EngineTest {
 protected:
  MeasuredLatency() : EngineTest(EngineOptions{.latency = std::nullopt, .anytime = false}) {}
};

TEST_F(MeasuredLatency, TheResultArrivesAfterTheCallsCpuTime) {
  engine_.new_goal(delivery("m1", "p2", "p3"), at("p1", 0));
  engine_.tick(at("p1", 0.5));  // a tiny problem: far less than half a second of CPU
  EXPECT_EQ(current(), "goto p2");
}

// The choice's checks share one budget of states: past it, a set not yet
// checked is "not known to fit", the best set known to fit is kept, and a
// goal never tried alone is set aside, never ended.
TEST(ChoiceBudget, KeepsTheBestSetKnownToFitAndEndsNoGoalItNeverTried) {
  const pddl::Domain domain = pddl::parse_domain(app::paper_domain_text(), "domain.pddl");
  FakePlanner fake;
  fake.refuse = [](const std::vector<std::string>& o) { return has(o, "g1") && has(o, "g2"); };
  GoalPlanningRequest request{
      .now = at("p2", 0),
      .goals = {guard("g1", "p1", 100, 50), guard("g2", "p3", 300, 50), guard("g3", "p3", 500, 50)},
      .max_expansions = 100'000,
      .anytime = false,
      .choice_states = 1};
  const GoalPlan cut = plan_for_goals(domain, fake, request, {});
  // All three together (refused), g1 alone (its states spend the budget),
  // then the plan for what is kept: nothing else was tried.
  EXPECT_EQ(cut.calls, 3);
  EXPECT_TRUE(cut.budget_spent);
  EXPECT_FALSE(cut.exact_choice);
  EXPECT_TRUE(cut.unreachable.empty());
  ASSERT_EQ(cut.suspended.size(), 2U);
  for (const auto& d : cut.suspended)
    EXPECT_EQ(d.reason, "the choice's budget was spent before a plan for it alone was tried") << d.goal.id;
  ASSERT_EQ(cut.kept.size(), 1U);
  EXPECT_EQ(cut.kept[0].id, "g1");
  EXPECT_THAT(cut.summary, HasSubstr("the choice's budget was spent"));
  // Without the budget the same goals keep g1 and g3: g2 clashes with g1 only.
  request.choice_states = 0;
  const GoalPlan whole = plan_for_goals(domain, fake, request, {});
  EXPECT_FALSE(whole.budget_spent);
  EXPECT_TRUE(whole.exact_choice);
  ASSERT_EQ(whole.suspended.size(), 1U);
  EXPECT_EQ(whole.suspended[0].goal.id, "g2");
  EXPECT_EQ(whole.kept.size(), 2U);
  EXPECT_GT(whole.calls, cut.calls);
}

// Spare-time goals (State::spare_time) are planned only in time the plan
// would spend waiting: taken when the plan with them ends no later, left
// out otherwise, and never a reason to set a goal aside.
class SpareTime : public ::testing::Test {
 protected:
  GoalPlan plan(const std::vector<Goal>& goals, std::vector<Goal> spare) {
    GoalPlanningRequest request{.now = at("p1", 0), .goals = goals, .max_expansions = 100'000, .anytime = false};
    request.now.spare_time = std::move(spare);
    return plan_for_goals(domain_, fake_, request, {});
  }
  static bool in_plan(const GoalPlan& r, const std::string& object) {
    return std::ranges::any_of(r.plan.steps, [&](const auto& s) { return has(s.args, object); });
  }

  pddl::Domain domain_ = pddl::parse_domain(app::paper_domain_text(), "domain.pddl");
  FakePlanner fake_;
};

TEST_F(SpareTime, TakenInTimeThePlanWouldWait) {
  // The Guard at p3 starts at 100: the robot, 20 s away, would wait 75 s;
  // the message from p2 to p3 is on its way and ends it no later.
  const GoalPlan alone = plan({guard("g1", "p3", 100, 20)}, {});
  const GoalPlan with = plan({guard("g1", "p3", 100, 20)}, {delivery("m9", "p2", "p3")});
  ASSERT_TRUE(with.found);
  EXPECT_THAT(with.spare_time, ::testing::ElementsAre("m9"));
  EXPECT_TRUE(in_plan(with, "m9"));
  EXPECT_LE(with.makespan, alone.makespan + kSpareTimeSlack);
  ASSERT_EQ(with.kept.size(), 1U) << "what the plan is for is the Guard alone";
  EXPECT_EQ(with.kept[0].id, "g1");
  EXPECT_THAT(with.summary, HasSubstr("and m9 in time it would wait"));
  EXPECT_EQ(with.calls, alone.calls + 1);
}

TEST_F(SpareTime, LeftOutWhenItWouldEndThePlanLater) {
  // 40 s of waiting, but the message from p3 back to p1 and on to p3
  // again takes longer: the plan is the Guard's alone.
  const GoalPlan with = plan({guard("g1", "p3", 65, 20)}, {delivery("m9", "p3", "p1")});
  ASSERT_TRUE(with.found);
  EXPECT_TRUE(with.spare_time.empty());
  EXPECT_FALSE(in_plan(with, "m9"));
  EXPECT_TRUE(with.suspended.empty());
  EXPECT_EQ(fake_.calls, 2) << "tried once, then left out";
}

TEST_F(SpareTime, NotTriedWhenThePlanNeverWaits) {
  const GoalPlan with = plan({delivery("m1", "p2", "p3")}, {delivery("m9", "p1", "p2")});
  ASSERT_TRUE(with.found);
  EXPECT_TRUE(with.spare_time.empty());
  EXPECT_EQ(fake_.calls, 1);
}

class Anytime : public EngineTest {
 protected:
  Anytime() : EngineTest(EngineOptions{}) {}
};

TEST_F(Anytime, AFirstPlanThenABetterOneForTheSameGoals) {
  for (const auto& [id, from, to] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"m1", "p3", "p1"}, {"m2", "p1", "p3"}, {"m3", "p2", "p1"}, {"m4", "p3", "p2"}})
    engine_.new_goal(delivery(id, from, to), at("p2", 0));
  engine_.take_notices();
  const int before = fake_.calls;
  engine_.tick(at("p2", 1));
  EXPECT_EQ(fake_.calls, before) << "both plans were computed at the request";
  ASSERT_NE(engine_.current(), nullptr);
  double makespan = 0;
  for (const auto& a : engine_.plan()) makespan = std::max(makespan, a.end());
  // The optimum, by the dynamic programme over task orders.
  paper::RobotInstance inst{line_world(), {"p2", 0.0}, {}};
  for (const auto& [id, from, to] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"m1", "p3", "p1"}, {"m2", "p1", "p3"}, {"m3", "p2", "p1"}, {"m4", "p3", "p2"}})
    inst.goals.deliveries.push_back({id, from, to});
  const double optimum = paper::optimal_makespan(inst);
  EXPECT_GE(makespan, optimum - 1e-9);
  EXPECT_LE(makespan, optimum + 0.02 * static_cast<double>(engine_.plan().size()) + 1e-9);
  EXPECT_EQ(engine_.calls(), 2) << "the first plan, and its improvement";
}

}  // namespace
}  // namespace mba::reactive
