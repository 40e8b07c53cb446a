#include "planner/move_relevance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "paper_problems/robot_problem.hpp"
#include "pddl/ground_task.hpp"
#include "pddl/parser.hpp"
#include "pddl/validator.hpp"
#include "planner/builtin_planner.hpp"
#include "planner/sequential_bound.hpp"
#include "robot_test_worlds.hpp"

namespace mba::planner {
namespace {

using namespace mba::paper;

using testing::robot_domain;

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

// A robot problem, ground, with its places, and the relevance test found
// for it (or not), reading the fluents as `read_everything` says.
class Robot {
 public:
  Robot(const RobotWorld& world, const RobotGoals& goals, bool read_everything = false)
      : domain_(robot_domain()),
        problem_(make_robot_problem(domain_, world, RobotNow{"p1", 0.0}, goals)),
        task_(pddl::ground(domain_, problem_)),
        bound_(task_),
        relevance_(MoveRelevance::find(task_, *bound_.locations(), bound_.group_atom(),
                                       std::vector<char>(task_.fluent_names.size(), read_everything ? 1 : 0))) {}

  [[nodiscard]] const pddl::Domain& domain() const { return domain_; }
  [[nodiscard]] const pddl::Problem& problem() const { return problem_; }
  [[nodiscard]] const pddl::GroundTask& task() const { return task_; }
  [[nodiscard]] const std::optional<MoveRelevance>& relevance() const { return relevance_; }

  [[nodiscard]] std::vector<std::string> needed(const pddl::State& state) const {
    std::vector<char> needed;
    relevance_->needed_places(state, 0, {}, needed);
    std::vector<std::string> names;
    for (std::size_t p = 0; p < needed.size(); ++p)
      if (needed[p] != 0)
        names.push_back(
            task_.atom_names[static_cast<std::size_t>(bound_.locations()->atom_of_place(static_cast<int>(p)))]);
    std::ranges::sort(names);
    return names;
  }
  [[nodiscard]] bool usable(const pddl::State& state, const char* action, const std::vector<std::string>& args) const {
    std::vector<char> usable;
    relevance_->usable_actions(state, 0, {}, usable);
    return usable[static_cast<std::size_t>(*task_.find_action(action, args))] != 0;
  }
  void set(pddl::State& state, const std::string& atom, bool value) const {
    const auto it = std::ranges::find(task_.atom_names, atom);
    ASSERT_NE(it, task_.atom_names.end()) << atom;
    state.atoms[static_cast<std::size_t>(it - task_.atom_names.begin())] = value;
  }

 private:
  pddl::Domain domain_;
  pddl::Problem problem_;
  pddl::GroundTask task_;
  SequentialBound bound_;
  std::optional<MoveRelevance> relevance_;
};

TEST(MoveRelevance, OnlyPlacesWhereSomethingIsLeftToDo) {
  const Robot robot(five_in_a_row(), {{DeliveryGoal{"m1", "p2", "p4"}}, {GuardGoal{"g1", "p5", 0, 10, 1000}}});
  ASSERT_TRUE(robot.relevance().has_value()) << "straight moves are shortest on a line";

  pddl::State state = robot.task().initial;
  EXPECT_EQ(robot.needed(state), (std::vector<std::string>{"(at r p2)", "(at r p4)", "(at r p5)"}));
  // For the relaxation and the successors: the moves to p1 and p3 are left out, nothing else.
  EXPECT_TRUE(robot.usable(state, "goto", {"r", "p1", "p2"}));
  EXPECT_TRUE(robot.usable(state, "goto", {"r", "p3", "p5"}));
  EXPECT_FALSE(robot.usable(state, "goto", {"r", "p2", "p3"}));
  EXPECT_FALSE(robot.usable(state, "goto", {"r", "p2", "p1"}));
  EXPECT_TRUE(robot.usable(state, "get-message", {"r", "m1", "p2"}));
  // The message picked up: its pick-up place is done with.
  robot.set(state, "(message-at m1 p2)", false);
  robot.set(state, "(carrying r m1)", true);
  EXPECT_EQ(robot.needed(state), (std::vector<std::string>{"(at r p4)", "(at r p5)"}));
  // The Guard done too: only the delivery's place is left.
  robot.set(state, "(guarded g1)", true);
  EXPECT_EQ(robot.needed(state), (std::vector<std::string>{"(at r p4)"}));
  // Delivered: nowhere is worth going.
  robot.set(state, "(carrying r m1)", false);
  robot.set(state, "(delivered m1)", true);
  EXPECT_TRUE(robot.needed(state).empty());
}

TEST(MoveRelevance, IsNotUsedWhereADetourIsShorter) {
  const Robot robot(testing::line_with_long_direct_way(), {{DeliveryGoal{"m1", "p1", "p3"}}, {}});
  EXPECT_FALSE(robot.relevance().has_value());

  // And the planner does go by p2, where nothing is to be done: 2 + 10 + 10 + 2.
  BuiltinPlanner planner{SearchOptions{}};
  const auto r =
      planner.plan(PlanRequest{&robot.domain(), &robot.problem(), std::chrono::seconds(5), true}, std::stop_token{});
  ASSERT_TRUE(r.has_plan()) << r.message;
  EXPECT_EQ(r.status, PlanStatus::SolvedOptimal);
  EXPECT_NEAR(r.makespan, 24.0, 0.1);
  EXPECT_TRUE(pddl::validate(robot.task(), *r.plan).valid);
}

TEST(MoveRelevance, IsNotUsedWhenWhatAMoveAddsUpIsRead) {
  // A condition on the distance travelled could make a detour useful.
  const Robot robot(five_in_a_row(), {{DeliveryGoal{"m1", "p2", "p4"}}, {}}, true);
  EXPECT_FALSE(robot.relevance().has_value());
}

}  // namespace
}  // namespace mba::planner
