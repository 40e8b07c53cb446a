#include "planner/move_relevance.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "pddl/ground_task.hpp"
#include "pddl/parser.hpp"
#include "pddl/validator.hpp"
#include "planner/builtin_planner.hpp"
#include "planner/robot_problem.hpp"
#include "planner/sequential_bound.hpp"

namespace mba::planner {
namespace {

pddl::Domain robot_domain() { return pddl::load_domain(std::string(MBA_SOURCE_DIR) + "/domains/mba/domain.pddl"); }

// Five places on a line, 10 m apart: every detour is at least as long as
// the straight way.
RobotWorld five_in_a_row() {
  RobotWorld w;
  for (int i = 0; i < 5; ++i) w.waypoints.push_back(std::string("p").append(std::to_string(i + 1)));
  w.distances.assign(5, std::vector<double>(5, 0.0));
  for (std::size_t i = 0; i < 5; ++i)
    for (std::size_t j = 0; j < 5; ++j)
      w.distances[i][j] = 10.0 * std::abs(static_cast<double>(i) - static_cast<double>(j));
  w.speed = 1.0;
  return w;
}

std::vector<std::string> needed_names(const pddl::GroundTask& task, const SequentialBound& bound,
                                      const MoveRelevance& relevance, const pddl::State& state) {
  std::vector<char> needed;
  relevance.needed_places(state, 0, {}, needed);
  std::vector<std::string> names;
  for (std::size_t p = 0; p < needed.size(); ++p)
    if (needed[p] != 0)
      names.push_back(task.atom_names[static_cast<std::size_t>(bound.locations()->atom_of_place(static_cast<int>(p)))]);
  std::ranges::sort(names);
  return names;
}

void set(const pddl::GroundTask& task, pddl::State& state, const std::string& atom, bool value) {
  const auto it = std::ranges::find(task.atom_names, atom);
  ASSERT_NE(it, task.atom_names.end()) << atom;
  state.atoms[static_cast<std::size_t>(it - task.atom_names.begin())] = value;
}

TEST(MoveRelevance, OnlyPlacesWhereSomethingIsLeftToDo) {
  const auto domain = robot_domain();
  const auto problem = make_robot_problem(domain, five_in_a_row(), RobotNow{"p1", 0.0},
                                          {{DeliveryGoal{"m1", "p2", "p4"}}, {GuardGoal{"g1", "p5", 0, 10, 1000}}});
  const auto task = pddl::ground(domain, problem);
  const SequentialBound bound(task);
  ASSERT_TRUE(bound.locations().has_value());
  std::vector<char> read(task.fluent_names.size(), 0);
  const auto relevance = MoveRelevance::find(task, *bound.locations(), bound.group_atom(), read);
  ASSERT_TRUE(relevance.has_value()) << "straight moves are shortest on a line";

  pddl::State state = task.initial;
  EXPECT_EQ(needed_names(task, bound, *relevance, state),
            (std::vector<std::string>{"(at r p2)", "(at r p4)", "(at r p5)"}));
  // For the relaxation and the successors: the moves to p1 and p3 are left out, nothing else.
  std::vector<char> usable;
  relevance->usable_actions(state, 0, {}, usable);
  const auto usable_action = [&](const char* name, std::vector<std::string> args) {
    return usable[static_cast<std::size_t>(*task.find_action(name, args))] != 0;
  };
  EXPECT_TRUE(usable_action("goto", {"r", "p1", "p2"}));
  EXPECT_TRUE(usable_action("goto", {"r", "p3", "p5"}));
  EXPECT_FALSE(usable_action("goto", {"r", "p2", "p3"}));
  EXPECT_FALSE(usable_action("goto", {"r", "p2", "p1"}));
  EXPECT_TRUE(usable_action("get-message", {"r", "m1", "p2"}));
  // The message picked up: its pick-up place is done with.
  set(task, state, "(message-at m1 p2)", false);
  set(task, state, "(free r)", false);
  set(task, state, "(carrying r m1)", true);
  EXPECT_EQ(needed_names(task, bound, *relevance, state), (std::vector<std::string>{"(at r p4)", "(at r p5)"}));
  // The Guard done too: only the delivery's place is left.
  set(task, state, "(guarded g1)", true);
  EXPECT_EQ(needed_names(task, bound, *relevance, state), (std::vector<std::string>{"(at r p4)"}));
  // Delivered: nowhere is worth going.
  set(task, state, "(carrying r m1)", false);
  set(task, state, "(delivered m1)", true);
  EXPECT_TRUE(needed_names(task, bound, *relevance, state).empty());
}

// p1 - p2 - p3, 10 m apart, and a direct way from p1 to p3 of 50 m.
RobotWorld detour_pays() { return RobotWorld{{"p1", "p2", "p3"}, {{0, 10, 50}, {10, 0, 10}, {50, 10, 0}}, 1.0, 2.0}; }

TEST(MoveRelevance, IsNotUsedWhereADetourIsShorter) {
  const auto domain = robot_domain();
  const auto problem =
      make_robot_problem(domain, detour_pays(), RobotNow{"p1", 0.0}, {{DeliveryGoal{"m1", "p1", "p3"}}, {}});
  const auto task = pddl::ground(domain, problem);
  const SequentialBound bound(task);
  std::vector<char> read(task.fluent_names.size(), 0);
  EXPECT_FALSE(MoveRelevance::find(task, *bound.locations(), bound.group_atom(), read).has_value());

  // And the planner does go by p2, where nothing is to be done: 2 + 10 + 10 + 2.
  BuiltinPlanner planner{SearchOptions{}};
  const auto r = planner.plan(PlanRequest{&domain, &problem, std::chrono::seconds(5), true}, std::stop_token{});
  ASSERT_TRUE(r.has_plan()) << r.message;
  EXPECT_EQ(r.status, PlanStatus::SolvedOptimal);
  EXPECT_NEAR(r.makespan, 24.0, 0.1);
  EXPECT_TRUE(pddl::validate(task, *r.plan).valid);
}

TEST(MoveRelevance, IsNotUsedWhenWhatAMoveAddsUpIsRead) {
  // A condition on the distance travelled makes detours possibly useful.
  const auto domain = robot_domain();
  const auto problem =
      make_robot_problem(domain, five_in_a_row(), RobotNow{"p1", 0.0}, {{DeliveryGoal{"m1", "p2", "p4"}}, {}});
  const auto task = pddl::ground(domain, problem);
  const SequentialBound bound(task);
  const std::vector<char> everything_read(task.fluent_names.size(), 1);
  EXPECT_FALSE(MoveRelevance::find(task, *bound.locations(), bound.group_atom(), everything_read).has_value());
}

}  // namespace
}  // namespace mba::planner
