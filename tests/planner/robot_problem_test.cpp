#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "paper_problems/robot_problem.hpp"
#include "pddl/ground_task.hpp"
#include "pddl/validator.hpp"
#include "planner/builtin_planner.hpp"
#include "robot_test_worlds.hpp"

namespace mba::planner {
namespace {

using namespace mba::paper;

using testing::robot_domain;

// p1 -10- p2 -10- p3 at 1 m/s.
RobotWorld line() { return RobotWorld{{"p1", "p2", "p3"}, {{0, 10, 20}, {10, 0, 10}, {20, 10, 0}}, 1.0, 2.0}; }

bool has_fact(const pddl::Problem& p, const std::string& name, const std::vector<std::string>& args) {
  return std::ranges::any_of(p.init, [&](const pddl::Atom& a) { return a.name == name && a.args == args; });
}

std::optional<double> value_of(const pddl::Problem& p, const std::string& name, const std::vector<std::string>& args) {
  for (const auto& [atom, value] : p.init_values)
    if (atom.name == name && atom.args == args) return value;
  return std::nullopt;
}

// The robot 4 m short of p3, on its way from p1: 16 m from p1, 6 from p2.
RobotNow on_the_way(double time) {
  RobotNow now{"here", time};
  now.pose = PoseAsPlace{"here", {16, 6, 4}};
  return now;
}

TEST(RobotProblem, ThePoseIsAPlaceOfItsOwnWithTheDistancesFromIt) {
  const auto domain = robot_domain();
  const auto p = make_robot_problem(domain, line(), on_the_way(0), {{DeliveryGoal{"m1", "p3", "p1"}}, {}});
  EXPECT_TRUE(has_fact(p, "at", {"r", "here"}));
  EXPECT_EQ(value_of(p, "distance", {"here", "p3"}), 4.0);
  EXPECT_EQ(value_of(p, "distance", {"p2", "here"}), 6.0);
  // The plan begins with the rest of the move under way: 4 s to p3, not the
  // 20 s from the nearest waypoint at the start, p1... nor a get-message
  // "at" p3 where the robot is not yet.
  BuiltinPlanner planner;
  const auto r = planner.plan(PlanRequest{&domain, &p, std::chrono::seconds(5), true}, std::stop_token{});
  ASSERT_TRUE(r.has_plan()) << r.message;
  ASSERT_FALSE(r.plan->steps.empty());
  EXPECT_EQ(r.plan->steps[0].signature(), "(goto r here p3)");
  EXPECT_NEAR(r.makespan, 4 + 2 + 20 + 2, 0.1);
  EXPECT_TRUE(pddl::validate(pddl::ground(domain, p), *r.plan).valid);
}

TEST(RobotProblem, APosePlaceThatClashesOrDoesNotMatchIsRefused) {
  const auto domain = robot_domain();
  RobotNow clash{"p2", 0};
  clash.pose = PoseAsPlace{"p2", {10, 0, 10}};
  EXPECT_THROW((void)make_robot_problem(domain, line(), clash, {}), std::invalid_argument);
  RobotNow short_table = on_the_way(0);
  short_table.pose->distances.pop_back();
  EXPECT_THROW((void)make_robot_problem(domain, line(), short_table, {}), std::invalid_argument);
}

// What the robot carries, as the problem's initial fluent says.
double carried(const pddl::Problem& p) {
  for (const auto& v : p.init_values)
    if (v.fluent == pddl::Atom{"carried", {"r"}}) return v.value;
  return -1.0;
}

TEST(RobotProblem, AMessageCarriedThatNoGoalNamesLeavesTheRobotFree) {
  const auto domain = robot_domain();
  RobotNow now{"p1", 0, std::string{"m9"}};
  const auto p = make_robot_problem(domain, line(), now, {{DeliveryGoal{"m1", "p2", "p3"}}, {}});
  EXPECT_EQ(carried(p), 0.0) << "m9's delivery was cancelled: it must not block m1";
  EXPECT_TRUE(has_fact(p, "message-at", {"m1", "p2"}));
  now.carrying = "m1";
  const auto q = make_robot_problem(domain, line(), now, {{DeliveryGoal{"m1", "p2", "p3"}}, {}});
  EXPECT_EQ(carried(q), 1.0);
  EXPECT_TRUE(has_fact(q, "carrying", {"r", "m1"}));
}

TEST(RobotProblem, GuardsOverlappingAtOnePlaceMergeIntoOne) {
  // Windows open 5 s early; periods: g1 [100, 160], g2 [150, 250] at p2
  // (overlap), g3 [240, 300] at p2 (overlaps g2 only: joins by the chain),
  // g4 [400, 450] at p2 (apart), g5 [120, 180] at p3 (elsewhere).
  const auto g = [](std::string name, std::string place, double from, double to) {
    return GuardGoal{std::move(name), std::move(place), from - 5, to - from, to};
  };
  const auto merged =
      merge_overlapping_guards({g("g1", "p2", 100, 160), g("g2", "p2", 150, 250), g("g3", "p2", 240, 300),
                                g("g4", "p2", 400, 450), g("g5", "p3", 120, 180)});
  ASSERT_EQ(merged.size(), 3U);
  EXPECT_THAT(merged[0].members, ::testing::ElementsAre("g1", "g2", "g3"));
  EXPECT_EQ(merged[0].guard.name, "g1");
  EXPECT_DOUBLE_EQ(merged[0].guard.start, 95.0);
  EXPECT_DOUBLE_EQ(merged[0].guard.duration, 200.0);
  EXPECT_DOUBLE_EQ(merged[0].guard.latest_end, 300.0);
  EXPECT_THAT(merged[1].members, ::testing::ElementsAre("g4"));
  EXPECT_THAT(merged[2].members, ::testing::ElementsAre("g5"));
  // In the problem: one guard object for the three, under way if any is.
  const auto domain = robot_domain();
  RobotNow now{"p2", 150};
  now.guarding = "g2";
  const auto p = make_robot_problem(domain, line(), now,
                                    {{}, {g("g1", "p2", 100, 160), g("g2", "p2", 150, 250), g("g3", "p2", 240, 300)}});
  EXPECT_EQ(std::ranges::count_if(p.objects, [](const auto& o) { return o.type == "guard"; }), 1);
  EXPECT_TRUE(has_fact(p, "guard-open", {"g1"})) << "under way: open now";
  EXPECT_NEAR(*value_of(p, "guard-duration", {"g1"}), 150 - 0.05, 1e-9) << "to the last one's end";
}

}  // namespace
}  // namespace mba::planner
