#include <gtest/gtest.h>

#include "pddl/ground_task.hpp"
#include "robot_fixture.hpp"

namespace mba::pddl {
namespace {

// m1 waits at p2 only: a get-message anywhere else needs a fact nothing can
// make true, and goes; the Gotos, the one get, the one give and the one
// Guard stay, and can still be found by name.
TEST(GroundTask, RemovesActionsThatCanNeverApply) {
  const Domain domain = testing::robot_domain();
  GroundTask task = ground(domain, testing::small_problem(domain));
  ASSERT_TRUE(task.find_action("get-message", {"r", "m1", "p1"}).has_value());
  const std::size_t before = task.actions.size();
  task.remove_unreachable_actions();
  EXPECT_EQ(before - task.actions.size(), 2U);  // get-message at p1 and at p3
  EXPECT_FALSE(task.find_action("get-message", {"r", "m1", "p1"}).has_value());
  EXPECT_FALSE(task.find_action("get-message", {"r", "m1", "p3"}).has_value());
  const auto get = task.find_action("get-message", {"r", "m1", "p2"});
  ASSERT_TRUE(get.has_value());
  EXPECT_EQ(task.actions[static_cast<std::size_t>(*get)].signature(), "(get-message r m1 p2)");
  EXPECT_TRUE(task.find_action("goto", {"r", "p3", "p1"}).has_value());
  EXPECT_TRUE(task.find_action("guard", {"r", "g1", "p1"}).has_value());
  EXPECT_TRUE(task.find_action("give-message", {"r", "m1", "p3"}).has_value());
}

}  // namespace
}  // namespace mba::pddl
