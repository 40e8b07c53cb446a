// The planner's goals and state from the DTW's tasks, as the paper's
// application file declares them: the same problems the paper's domain
// fixtures write by hand.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "application/application_file.hpp"
#include "application/paper_application.hpp"
#include "application/planning_state.hpp"
#include "application/task_goals.hpp"
#include "nav/distance_table.hpp"
#include "paper_problems/robot_problem.hpp"

namespace mba::app {
namespace {

Task guard_task(std::uint64_t id, const std::string& area, double start, double duration, const std::string& request) {
  Task t;
  t.id = TaskId{id};
  t.type = "Guard";
  t.params = {
      {"area", WaypointRef{area}}, {"start", at_seconds(start)}, {"duration", seconds(duration)}, {"request", request}};
  return t;
}

Task delivery_task(std::uint64_t id, const std::string& from, const std::string& to, const std::string& stage,
                   const std::string& request) {
  Task t;
  t.id = TaskId{id};
  t.type = "Deliver-Message";
  t.params = {{"from", WaypointRef{from}}, {"to", WaypointRef{to}}, {"stage", stage}, {"request", request}};
  return t;
}

class TaskGoals : public ::testing::Test {
 protected:
  std::vector<TaskGoal> goals(const std::vector<Task>& open, double now, bool held = false) const {
    return maker.goals(
        open, now, [&](const Task&, const std::string&) { return held; },
        [](std::string_view name) { return name.size() == 2 && name[0] == 'p'; });
  }
  template <class T>
  static std::vector<T> sorted(std::vector<T> v) {
    std::ranges::sort(v, [](const T& a, const T& b) { return fmt(a) < fmt(b); });
    return v;
  }
  static std::string fmt(const pddl::Atom& a) {
    std::string s = a.name;
    for (const auto& x : a.args) s += " " + x;
    return s;
  }
  static std::string fmt(const pddl::FluentValue& v) { return fmt(v.fluent) + " = " + std::to_string(v.value); }
  static std::string fmt(const pddl::TimedLiteral& l) {
    return std::to_string(l.time) + (l.positive ? " " : " not ") + fmt(l.atom);
  }
  static std::string fmt(const pddl::TypedName& n) { return n.name + " - " + n.type; }

  Application app = paper_application();
  GoalMaker maker{app, app.constants};
};

TEST_F(TaskGoals, AGuardOpensItsWindowEarlyAndClosesItAtItsEnd) {
  const auto g = goals({guard_task(4, "p6", 300, 200, "guard1")}, 100);
  ASSERT_EQ(g.size(), 1U);
  const reactive::Goal& goal = g[0].goal;
  EXPECT_EQ(goal.id, "guard1");
  EXPECT_EQ(goal.priority, 10.0);
  EXPECT_EQ(goal.deadline, 500.0);
  ASSERT_EQ(goal.part.timed.size(), 2U);
  EXPECT_EQ(goal.part.timed[0].at, 290.0) << "guard_early: 10 s";
  EXPECT_EQ(goal.part.timed[1].at, 500.0);
  ASSERT_EQ(goal.part.fluents.size(), 1U);
  EXPECT_EQ(goal.part.fluents[0].value, 200.0);
}

TEST_F(TaskGoals, AGuardTheRobotHoldsLastsWhatRemainsOfItsPeriod) {
  const auto g = goals({guard_task(4, "p6", 300, 200, "guard1")}, 350, true);
  ASSERT_EQ(g.size(), 1U);
  EXPECT_EQ(g[0].goal.part.timed[0].at, 350.0) << "open from now";
  EXPECT_NEAR(g[0].goal.part.fluents[0].value, 149.95, 1e-9);
  const auto early = goals({guard_task(4, "p6", 300, 200, "guard1")}, 200, true);
  EXPECT_EQ(early[0].goal.part.timed[0].at, 290.0) << "before its window opens, the robot there holds nothing yet";
}

TEST_F(TaskGoals, GuardsOverlappingAtOnePlaceArePlannedAsOneAndEachAlone) {
  const auto g = goals({guard_task(4, "p2", 30, 60, "g1"), guard_task(5, "p2", 60, 60, "g2"),
                        guard_task(6, "p3", 60, 60, "g3"), guard_task(7, "p2", 500, 60, "g4")},
                       0);
  ASSERT_EQ(g.size(), 3U);
  EXPECT_EQ(g[0].goal.id, "g1-g2");
  EXPECT_THAT(g[0].tasks, ::testing::ElementsAre(TaskId{4}, TaskId{5}));
  EXPECT_EQ(g[0].goal.part.fluents[0].value, 90.0) << "from 30 s to 120 s";
  EXPECT_EQ(g[0].goal.deadline, 120.0);
  // Each member as it would be planned alone, for when the whole does not fit.
  ASSERT_EQ(g[0].goal.members.size(), 2U);
  EXPECT_EQ(g[0].goal.members[0].id, "g1");
  EXPECT_EQ(g[0].goal.members[0].part.fluents[0].value, 60.0);
  EXPECT_EQ(g[0].goal.members[0].deadline, 90.0);
  EXPECT_EQ(g[0].goal.members[1].id, "g2");
  EXPECT_EQ(g[0].goal.members[1].deadline, 120.0);
  EXPECT_TRUE(g[1].goal.members.empty());
  EXPECT_EQ(g[1].goal.id, "g3") << "at another place";
  EXPECT_EQ(g[2].goal.id, "g4") << "later: no overlap";
}

TEST_F(TaskGoals, MessagesOnBoardAreCarriedEachAddingOneToWhatTheRobotCarries) {
  const auto g = goals({delivery_task(3, "p3", "p8", "give", "msg1"), delivery_task(4, "p1", "p2", "give", "msg2")}, 0);
  ASSERT_EQ(g.size(), 2U);
  EXPECT_FALSE(g[0].goal.deadline) << "a delivery can always wait";
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_THAT(g[i].goal.part.facts, ::testing::Contains(pddl::Atom{"carrying", {"r", i == 0 ? "msg1" : "msg2"}}));
    ASSERT_EQ(g[i].goal.part.adds.size(), 1U);
    EXPECT_EQ(g[i].goal.part.adds[0].fluent, (pddl::Atom{"carried", {"r"}}));
    EXPECT_EQ(g[i].goal.part.adds[0].value, 1.0);
  }
}

TEST_F(TaskGoals, ARequestIdThatIsNoPlainNameOrIsTakenGivesAnObjectNameOfItsOwn) {
  const auto g = goals({delivery_task(3, "p3", "p8", "get", "Msg 1"), delivery_task(4, "p3", "p8", "get", "p5"),
                        delivery_task(5, "p3", "p8", "get", "r")},
                       0);
  EXPECT_EQ(g[0].goal.id, "m3");
  EXPECT_EQ(g[1].goal.id, "m4") << "a waypoint's name";
  EXPECT_EQ(g[2].goal.id, "m5") << "the robot's name";
}

// The problem from the application file, against the one the paper's
// fixtures write directly, for the same robot, world and tasks.
TEST_F(TaskGoals, TheFileMakesTheProblemThePaperDomainFixturesWrite) {
  const nav::WaypointMap places = nav::load_waypoints(MBA_SOURCE_DIR "/maps/office.waypoints.yaml");
  const nav::CostMap costs{places.map.grid, {.robot_radius = 0.32}};
  const PlanningSpeeds speeds{0.4, 0.5, 1.0};
  nav::SweepCache sweeps{costs};
  const PlanningStateMaker states{app, sweeps, places, speeds, app.constants};
  const reactive::State state = states.now(100, places.at("p1").position, 1.0);
  const std::vector<Task> open{guard_task(4, "p6", 300, 200, "guard1"), delivery_task(5, "p3", "p8", "give", "msg1")};
  const auto made = goals(open, 100);
  std::vector<reactive::Goal> from_file;
  for (const auto& g : made) from_file.push_back(g.goal);
  const pddl::Problem p = reactive::make_problem(app.planning->domain, state, from_file);

  const nav::DistanceTable table(costs, places.waypoints);
  paper::RobotWorld world{table.names(), {}, 0.4, 5.0};
  world.capacity = app.constants.at("message_capacity");
  for (std::size_t i = 0; i < table.size(); ++i) {
    world.distances.emplace_back();
    for (std::size_t j = 0; j < table.size(); ++j)
      world.distances[i].push_back(i == j ? 0.0 : *table.between(i, j) + 1.0);
  }
  paper::RobotNow now{"p1", 100};
  now.carrying = "msg1";
  const pddl::Problem q = paper::make_robot_problem(
      app.planning->domain, world, now,
      {{paper::DeliveryGoal{"msg1", "p3", "p8"}}, {paper::GuardGoal{"guard1", "p6", 290, 200, 500}}});

  const auto names = [](const auto& v) {
    std::vector<std::string> out;
    for (const auto& x : v) out.push_back(fmt(x));
    std::ranges::sort(out);
    return out;
  };
  EXPECT_EQ(names(p.objects), names(q.objects));
  EXPECT_EQ(names(p.init), names(q.init));
  EXPECT_EQ(names(p.init_values), names(q.init_values));
  EXPECT_EQ(names(p.timed_literals), names(q.timed_literals));
  EXPECT_EQ(p.metric, q.metric);
  ASSERT_EQ(state.at_top_speed.size(), 1U);
  EXPECT_EQ(state.at_top_speed[0].value, 0.5) << "the speed fluent at the top speed";
}

}  // namespace
}  // namespace mba::app

namespace mba::app {
namespace {

double fluent_of(const reactive::State& s, const pddl::Atom& a) {
  for (const auto& f : s.world.fluents)
    if (f.fluent == a) return f.value;
  ADD_FAILURE() << "no fluent " << a.name;
  return -1.0;
}

// A talk and a Guard in one room at once: the robot without the planner
// keeps both by standing there, so the planner plans them as one stay.
TEST(ChallengeTaskGoals, AGuardAndATalkInOneRoomAtOnceArePlannedAsOneStay) {
  const Application app = load_application(MBA_SOURCE_DIR "/applications/challenge.yaml");
  const GoalMaker maker{app, app.constants};
  Task talk;
  talk.id = TaskId{8};
  talk.type = "Give-Talk";
  talk.params = {{"room", WaypointRef{"room_b"}},
                 {"start", at_seconds(1318)},
                 {"duration", seconds(262)},
                 {"request", std::string{"talk"}}};
  const auto goals_of = [&](const std::vector<Task>& open) {
    return maker.goals(
        open, 0.0, [](const Task&, const std::string&) { return false; }, [](std::string_view) { return false; });
  };
  const auto together = goals_of({guard_task(7, "room_b", 1435, 92, "guard1"), talk});
  ASSERT_EQ(together.size(), 1U);
  EXPECT_EQ(together[0].goal.id, "guard1-talk");
  EXPECT_THAT(together[0].tasks, ::testing::ElementsAre(TaskId{7}, TaskId{8}));
  EXPECT_EQ(together[0].goal.deadline, 1580.0) << "over the union, to the talk's end";
  ASSERT_EQ(together[0].goal.members.size(), 2U);
  EXPECT_EQ(together[0].goal.members[1].deadline, 1580.0);
  EXPECT_EQ(together[0].goal.members[1].part.goal[0].name, "talk-given") << "the talk alone, as its own type";
  // In another room, or after the talk, they stay two goals.
  EXPECT_EQ(goals_of({guard_task(7, "room_a", 1435, 92, "guard1"), talk}).size(), 2U);
  EXPECT_EQ(goals_of({guard_task(7, "room_b", 1600, 92, "guard1"), talk}).size(), 2U);
}

// The Challenge's plans keep the battery above what Survive asks for at
// each place: the state says how far each place is from the dock.
TEST(ChallengePlanningState, SaysHowFarEachPlaceAndTheRobotAreFromTheDock) {
  const Application app = load_application(MBA_SOURCE_DIR "/applications/challenge.yaml");
  const nav::WaypointMap places = nav::load_waypoints(MBA_SOURCE_DIR "/maps/conference.waypoints.yaml");
  const nav::CostMap costs{places.map.grid, {.robot_radius = 0.32}};
  nav::SweepCache sweeps{costs};
  const PlanningStateMaker states{app, sweeps, places, PlanningSpeeds{0.4, 0.5, 1.0}, app.constants};
  const reactive::State at_desk = states.at("desk", 0.0, 0.8);
  EXPECT_DOUBLE_EQ(fluent_of(at_desk, {"to-dock", {"dock"}}), 0.0);
  const double desk = fluent_of(at_desk, {"to-dock", {"desk"}});
  EXPECT_DOUBLE_EQ(desk, fluent_of(at_desk, {"distance", {"desk", "dock"}}));
  EXPECT_GT(desk, 5.0) << "the desk is across the floor from the dock";
  const double lounge = fluent_of(at_desk, {"to-dock", {"lounge"}});
  EXPECT_GT(lounge, desk) << "the lounge is at the far end";
  // Between places the robot stands at no waypoint: its own place has one too.
  const Vec2 between = (places.at("desk").position + places.at("hall").position) * 0.5;
  const reactive::State moving = states.now(0.0, between, 0.8);
  EXPECT_DOUBLE_EQ(fluent_of(moving, {"to-dock", {"here"}}), fluent_of(moving, {"distance", {"here", "dock"}}));
  EXPECT_DOUBLE_EQ(fluent_of(moving, {"dock-factor", {}}), app.constants.at("dock_factor"));
  // Below top_up_below (0.7) a plan charges in time it would wait; above, not.
  ASSERT_EQ(states.at("desk", 0.0, 0.65).spare_time.size(), 1U);
  EXPECT_EQ(states.at("desk", 0.0, 0.65).spare_time[0].id, "(charged r)");
  EXPECT_EQ(states.at("desk", 0.0, 0.65).spare_time[0].part.goal.at(0), (pddl::Atom{"charged", {"r"}}));
  EXPECT_TRUE(at_desk.spare_time.empty()) << "at 0.8";
}

}  // namespace
}  // namespace mba::app
