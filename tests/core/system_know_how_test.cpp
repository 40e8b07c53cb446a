#include <gtest/gtest.h>

#include "core/system_know_how.hpp"
#include "fixture.hpp"

namespace mba {
namespace {

class SnowTest : public ::testing::Test {
 protected:
  testing::Workspace w;
  SystemKnowHow snow;
  Task goto_task(Vec2 target) { return *w.dtw.find(w.dtw.add(w.sources.navigate, {"Goto", {{"target", target}}, {}})); }
};

TEST_F(SnowTest, MapsSelectedTasksToTheirBehaviorsWithTranslatedParameters) {
  snow.bind("Goto", "Goto", [](const Task& t) {
    return Parameters{{"goal", *t.params.find("target")}, {"tolerance", 0.2}};
  });
  snow.bind("Avoid", "Avoid");
  const Task a = *w.dtw.find(w.dtw.add(w.sources.survive, {"Avoid", {}, {}}));
  const Task g = goto_task({1, 2});
  const Task unbound = *w.dtw.find(w.proceed("p3"));
  const std::vector<Task> selected{a, g, unbound};
  const auto acts = snow.activations(selected);
  ASSERT_EQ(acts.size(), 2U);
  EXPECT_EQ(acts[0].behavior, "Avoid");
  EXPECT_EQ(acts[0].task, a.id);
  EXPECT_TRUE(acts[0].params.empty());
  EXPECT_EQ(acts[1].behavior, "Goto");
  EXPECT_EQ(*acts[1].params.get<Vec2>("goal"), (Vec2{1, 2}));
  EXPECT_EQ(*acts[1].params.get<double>("tolerance"), 0.2);
}

TEST_F(SnowTest, TheNewestTaskDrivesASharedBehavior) {
  snow.bind("Goto", "Goto");
  const std::vector<Task> selected{goto_task({1, 1}), goto_task({5, 5})};
  const auto acts = snow.activations(selected);
  ASSERT_EQ(acts.size(), 1U);
  EXPECT_EQ(acts[0].task, selected[1].id);
  EXPECT_EQ(*acts[0].params.get<Vec2>("target"), (Vec2{5, 5}));
}

TEST_F(SnowTest, ResultsBecomeTaskStatusAndProgress) {
  snow.bind("Goto", "Goto");
  const Task g = goto_task({1, 1});
  snow.report(w.dtw, g, {BehaviorState::Running, 0.25, {}});
  EXPECT_EQ(w.dtw.find(g.id)->status, TaskStatus::Active);
  EXPECT_DOUBLE_EQ(w.dtw.find(g.id)->progress, 0.25);
  snow.report(w.dtw, g, {BehaviorState::Succeeded, 1.0, {}});
  EXPECT_EQ(w.dtw.find(g.id)->status, TaskStatus::Succeeded);
  snow.report(w.dtw, g, {BehaviorState::Failed, 1.0, {}});
  EXPECT_EQ(w.dtw.find(g.id)->status, TaskStatus::Succeeded) << "a finished task keeps its status";
  const Task f = goto_task({2, 2});
  snow.report(w.dtw, f, {BehaviorState::Failed, 0.0, "blocked"});
  EXPECT_EQ(w.dtw.find(f.id)->status, TaskStatus::Failed);
}

TEST_F(SnowTest, ABindingMayMapResultsItsOwnWay) {
  snow.bind("Avoid", "Avoid", {}, [](const BehaviorResult&) { return TaskStatus::Active; });
  const Task a = *w.dtw.find(w.dtw.add(w.sources.survive, {"Avoid", {}, {}}));
  snow.report(w.dtw, a, {BehaviorState::Succeeded, 1.0, {}});
  EXPECT_EQ(w.dtw.find(a.id)->status, TaskStatus::Active);
}

TEST_F(SnowTest, ReportingOnARemovedTaskIsHarmless) {
  const Task g = goto_task({1, 1});
  w.dtw.remove(g.id);
  EXPECT_NO_THROW(snow.report(w.dtw, g, {BehaviorState::Succeeded, 1.0, {}}));
}

TEST_F(SnowTest, RefusesToBindATypeTwice) {
  snow.bind("Goto", "Goto");
  EXPECT_THROW(snow.bind("Goto", "Other"), std::invalid_argument);
  EXPECT_EQ(snow.binding_for("Goto")->behavior, "Goto");
  EXPECT_EQ(snow.binding_for("Rest"), nullptr);
}

}  // namespace
}  // namespace mba
