#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/behavior_layer.hpp"
#include "fixture.hpp"

namespace mba {
namespace {

using ::testing::ElementsAre;

// A behavior whose output the test sets, and which records what it was told.
struct ScriptedBehavior final : Behavior {
  struct Log {
    std::vector<std::string> calls;
    BehaviorOutput output;
    std::optional<Pose2> pose_seen;
  };
  explicit ScriptedBehavior(Log& shared) : log(shared) {}
  void activate(const Parameters& params) override {
    log.calls.push_back("activate " + (params.empty() ? std::string{} : format_value(params.begin()->second)));
  }
  void deactivate() override { log.calls.push_back("deactivate"); }
  BehaviorOutput compute(const Percepts& p, TimePoint) override {
    log.pose_seen = p.pose();
    return log.output;
  }
  Log& log;
};

struct RecordingObserver final : DecisionObserver {
  void on_selection(TimePoint, std::span<const TaskId> sel, std::span<const TaskId> desel) override {
    lines.push_back("selection +" + std::to_string(sel.size()) + " -" + std::to_string(desel.size()));
  }
  void on_activation(TimePoint, std::string_view b, TaskId t, bool active) override {
    lines.push_back(std::string{b} + (active ? " on " : " off ") + std::to_string(t.value));
  }
  void on_exploitation(TimePoint, std::string_view b, bool exploited) override {
    lines.push_back(std::string{b} + (exploited ? " exploited" : " not exploited"));
  }
  std::vector<std::string> lines;
};

class BehaviorLayerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    snow.bind("Avoid", "Avoid");
    snow.bind("Goto", "Goto");
    layer.add_behavior("Avoid", std::make_unique<ScriptedBehavior>(avoid));
    layer.add_behavior("Goto", std::make_unique<ScriptedBehavior>(go));
    layer.add_observer(observer);
  }
  TaskId add_goto(Vec2 target) {
    const TaskId id = w.dtw.add(w.sources.obey, {"Goto", {{"target", target}}, {}});
    w.dtw.recommend(w.sources.obey, id, Recommendation::Recommend);
    return id;
  }
  MotorCommand cycle() { return layer.cycle({}, w.clock.now()).command; }

  testing::Workspace w;
  SystemKnowHow snow;
  BehaviorLayer layer{w.dtw, snow, std::make_unique<SubsumptionArbiter>(std::vector<std::string>{"Avoid", "Goto"})};
  ScriptedBehavior::Log avoid;
  ScriptedBehavior::Log go;
  RecordingObserver observer;
};

TEST_F(BehaviorLayerTest, ActivatesTheBehaviorsOfSelectedTasksAndReportsBack) {
  const TaskId g = add_goto({1, 2});
  go.output.command = MotorCommand{0.5, 0.0};
  go.output.result.progress = 0.5;
  EXPECT_EQ(cycle(), (MotorCommand{0.5, 0.0}));
  EXPECT_THAT(go.calls, ElementsAre("activate (1,2)"));
  EXPECT_TRUE(avoid.calls.empty());
  EXPECT_TRUE(layer.is_active("Goto"));
  EXPECT_TRUE(layer.is_exploited("Goto"));
  EXPECT_EQ(w.dtw.find(g)->status, TaskStatus::Active);
  EXPECT_DOUBLE_EQ(w.dtw.find(g)->progress, 0.5);
  EXPECT_THAT(observer.lines, ElementsAre("selection +1 -0", "Goto on 1", "Goto exploited"));
}

TEST_F(BehaviorLayerTest, AvoidSubsumesOnlyWhenItActs) {
  const TaskId a = w.dtw.add(w.sources.survive, {"Avoid", {}, {}});
  w.dtw.recommend(w.sources.survive, a, Recommendation::Recommend);
  add_goto({1, 2});
  go.output.command = MotorCommand{0.5, 0.0};
  cycle();
  EXPECT_TRUE(layer.is_active("Avoid"));
  EXPECT_FALSE(layer.is_exploited("Avoid"));
  EXPECT_TRUE(layer.is_exploited("Goto"));
  avoid.output.command = MotorCommand{0.0, 1.0};
  EXPECT_EQ(cycle(), (MotorCommand{0.0, 1.0}));
  EXPECT_TRUE(layer.is_exploited("Avoid"));
  EXPECT_FALSE(layer.is_exploited("Goto"));
  EXPECT_TRUE(layer.is_active("Goto")) << "subsumed, not deactivated";
}

TEST_F(BehaviorLayerTest, SuccessEndsTheTaskAndTheNextCycleDeactivates) {
  const TaskId g = add_goto({1, 2});
  go.output.result.state = BehaviorState::Succeeded;
  cycle();
  EXPECT_EQ(w.dtw.find(g)->status, TaskStatus::Succeeded);
  cycle();
  EXPECT_FALSE(layer.is_active("Goto"));
  EXPECT_THAT(go.calls, ElementsAre("activate (1,2)", "deactivate"));
}

TEST_F(BehaviorLayerTest, ADeselectedTaskGoesBackToPending) {
  const TaskId g = add_goto({1, 2});
  cycle();
  w.dtw.recommend(w.sources.plan, g, Recommendation::Discourage);
  cycle();
  EXPECT_EQ(w.dtw.find(g)->status, TaskStatus::Pending);
  EXPECT_FALSE(layer.is_active("Goto"));
  EXPECT_THAT(observer.lines, ElementsAre("selection +1 -0", "Goto on 1", "selection +0 -1", "Goto off 1"));
}

TEST_F(BehaviorLayerTest, ANewerTaskTakesTheBehaviorOver) {
  const TaskId first = add_goto({1, 2});
  cycle();
  const TaskId second = add_goto({3, 4});
  cycle();
  EXPECT_THAT(go.calls, ElementsAre("activate (1,2)", "activate (3,4)"));
  EXPECT_EQ(w.dtw.find(first)->status, TaskStatus::Pending);
  EXPECT_EQ(w.dtw.find(second)->status, TaskStatus::Active);
}

TEST_F(BehaviorLayerTest, NewParametersReachAnActiveBehavior) {
  const TaskId g = add_goto({1, 2});
  cycle();
  w.dtw.modify(g, {{"target", Vec2{7, 7}}});
  cycle();
  cycle();
  EXPECT_THAT(go.calls, ElementsAre("activate (1,2)", "activate (7,7)"));
}

TEST_F(BehaviorLayerTest, APoseEstimateReachesTheBehaviorsComputedAfterIt) {
  const TaskId a = w.dtw.add(w.sources.survive, {"Avoid", {}, {}});
  w.dtw.recommend(w.sources.survive, a, Recommendation::Recommend);
  add_goto({1, 2});
  avoid.output.pose_estimate = PoseEstimate{{{4.0, 5.0}, 1.0}, {}};
  const CycleOutput out = layer.cycle({}, w.clock.now());
  ASSERT_TRUE(out.pose_estimate);
  EXPECT_EQ(avoid.pose_seen, Pose2{});
  EXPECT_EQ(go.pose_seen, (Pose2{{4.0, 5.0}, 1.0}));
}

TEST_F(BehaviorLayerTest, RefusesDuplicateOrMissingBehaviors) {
  EXPECT_THROW(layer.add_behavior("Goto", std::make_unique<ScriptedBehavior>(go)), std::invalid_argument);
  EXPECT_THROW(layer.add_behavior("Null", nullptr), std::invalid_argument);
  EXPECT_THROW(BehaviorLayer(w.dtw, snow, nullptr), std::invalid_argument);
  EXPECT_THAT(layer.behavior_names(), ElementsAre("Avoid", "Goto"));
}

}  // namespace
}  // namespace mba
