#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>

#include "fixture.hpp"

namespace mba {
namespace {

using ::testing::ElementsAre;

struct Recorded {
  TaskEventKind kind;
  std::uint64_t task;
  friend bool operator==(const Recorded&, const Recorded&) = default;
};

void PrintTo(const Recorded& r, std::ostream* os) { *os << to_string(r.kind) << " " << r.task; }

class TaskWorkspaceTest : public ::testing::Test {
 protected:
  Subscription record(TaskEventFilter filter = {}) {
    return w.dtw.subscribe(std::move(filter), [this](const TaskEvent& e) {
      events.push_back({e.kind, e.task.id.value});
      sequences.push_back(e.sequence);
    });
  }
  testing::Workspace w;
  std::vector<Recorded> events;
  std::vector<std::uint64_t> sequences;
};

TEST_F(TaskWorkspaceTest, AddsTasksAsATree) {
  w.clock.set(at_seconds(252));
  const TaskId d = w.deliver("p3", "p8");
  const TaskId p1 = w.proceed("p3", d);
  const TaskId p2 = w.proceed("p8", d);
  EXPECT_EQ(d.value, 1U);
  const Task task = *w.dtw.find(d);
  EXPECT_THAT(task.children, ElementsAre(p1, p2));
  EXPECT_EQ(task.source, w.sources.obey);
  EXPECT_EQ(task.created, at_seconds(252));
  EXPECT_EQ(task.status, TaskStatus::Pending);
  EXPECT_EQ(w.dtw.find(p2)->parent, d);
  EXPECT_EQ(w.dtw.query({.parent = d}).size(), 2U);
}

TEST_F(TaskWorkspaceTest, RefusesWhatDoesNotFit) {
  EXPECT_THROW(w.dtw.add(w.sources.obey, {"Dance", {}, {}}), TaskError);
  EXPECT_THROW(w.dtw.add(w.sources.obey, {"ProceedTo", {}, {}}), TaskError);
  EXPECT_THROW(w.dtw.add(SourceId{99}, {"Avoid", {}, {}}), TaskError);
  EXPECT_THROW(w.proceed("p1", TaskId{42}), TaskError);
  EXPECT_THROW(w.dtw.modify(TaskId{42}, {}), TaskError);
  EXPECT_THROW(w.dtw.set_status(TaskId{42}, TaskStatus::Active), TaskError);
  EXPECT_THROW(w.dtw.remove(TaskId{42}), TaskError);
  EXPECT_THROW(w.dtw.recommend(w.sources.obey, TaskId{42}, Recommendation::Recommend), TaskError);
  EXPECT_TRUE(w.dtw.query().empty());
}

TEST_F(TaskWorkspaceTest, ModifyValidatesAndTellsOnlyOfRealChanges) {
  const TaskId p = w.proceed("p3");
  auto sub = record();
  w.clock.set(at_seconds(10));
  w.dtw.modify(p, {{"destination", WaypointRef{"p6"}}});
  w.dtw.modify(p, {{"destination", WaypointRef{"p6"}}});
  EXPECT_THROW(w.dtw.modify(p, {{"destination", 1.0}}), TaskError);
  EXPECT_THAT(events, ElementsAre(Recorded{TaskEventKind::Modified, p.value}));
  EXPECT_EQ(w.dtw.find(p)->params.get<WaypointRef>("destination")->name, "p6");
  EXPECT_EQ(w.dtw.find(p)->changed, at_seconds(10));
}

TEST_F(TaskWorkspaceTest, DoneTasksKeepTheirStatus) {
  const TaskId p = w.proceed("p3");
  w.dtw.set_status(p, TaskStatus::Active);
  w.dtw.set_status(p, TaskStatus::Succeeded);
  EXPECT_THROW(w.dtw.set_status(p, TaskStatus::Active), TaskError);
  EXPECT_THROW(w.dtw.modify(p, {{"destination", WaypointRef{"p1"}}}), TaskError);
  EXPECT_THROW(w.proceed("p1", p), TaskError);
  EXPECT_EQ(w.dtw.find(p)->status, TaskStatus::Succeeded);
}

TEST_F(TaskWorkspaceTest, CancellingCancelsTheOpenSubtree) {
  const TaskId d = w.deliver("p3", "p8");
  const TaskId get = w.proceed("p3", d);
  const TaskId give = w.proceed("p8", d);
  w.dtw.set_status(get, TaskStatus::Succeeded);
  auto sub = record({.kinds = {TaskEventKind::StatusChanged}});
  w.dtw.set_status(d, TaskStatus::Cancelled);
  EXPECT_THAT(events, ElementsAre(Recorded{TaskEventKind::StatusChanged, d.value},
                                  Recorded{TaskEventKind::StatusChanged, give.value}));
  EXPECT_EQ(w.dtw.find(get)->status, TaskStatus::Succeeded);
  EXPECT_EQ(w.dtw.find(give)->status, TaskStatus::Cancelled);
}

TEST_F(TaskWorkspaceTest, RemovingRemovesTheSubtreeChildrenFirst) {
  const TaskId d = w.deliver("p3", "p8");
  const TaskId get = w.proceed("p3", d);
  const TaskId other = w.proceed("p1");
  auto sub = record();
  w.dtw.remove(d);
  EXPECT_THAT(events,
              ElementsAre(Recorded{TaskEventKind::Removed, get.value}, Recorded{TaskEventKind::Removed, d.value}));
  EXPECT_FALSE(w.dtw.find(d));
  EXPECT_FALSE(w.dtw.find(get));
  EXPECT_TRUE(w.dtw.find(other));
}

TEST_F(TaskWorkspaceTest, RemovingAChildDetachesItFromItsParent) {
  const TaskId d = w.deliver("p3", "p8");
  const TaskId get = w.proceed("p3", d);
  w.dtw.remove(get);
  EXPECT_TRUE(w.dtw.find(d)->children.empty());
}

TEST_F(TaskWorkspaceTest, RecommendationsReplaceTheSourcesPreviousOne) {
  const TaskId p = w.proceed("p3");
  auto sub = record({.kinds = {TaskEventKind::RecommendationChanged}});
  w.dtw.recommend(w.sources.select_task, p, Recommendation::Recommend);
  w.dtw.recommend(w.sources.select_task, p, Recommendation::Recommend);
  w.dtw.recommend(w.sources.plan, p, Recommendation::Discourage);
  w.dtw.recommend(w.sources.select_task, p, Recommendation::Neutral);
  EXPECT_EQ(events.size(), 3U);
  EXPECT_EQ(w.dtw.recommendation(w.sources.select_task, p), Recommendation::Neutral);
  EXPECT_EQ(w.dtw.recommendation(w.sources.plan, p), Recommendation::Discourage);
  EXPECT_THAT(w.dtw.recommendations(p), ElementsAre(SourceRecommendation{w.sources.plan, Recommendation::Discourage}));
}

TEST_F(TaskWorkspaceTest, RecommendationEventsSayWhoAndWhatBefore) {
  const TaskId p = w.proceed("p3");
  std::vector<TaskEvent> seen;
  auto sub = w.dtw.subscribe({.kinds = {TaskEventKind::RecommendationChanged}},
                             [&](const TaskEvent& e) { seen.push_back(e); });
  w.dtw.recommend(w.sources.plan, p, Recommendation::Recommend);
  w.dtw.recommend(w.sources.plan, p, Recommendation::Discourage);
  ASSERT_EQ(seen.size(), 2U);
  EXPECT_EQ(seen[1].recommender, w.sources.plan);
  EXPECT_EQ(seen[1].previous_recommendation, Recommendation::Recommend);
  EXPECT_EQ(seen[1].recommendation, Recommendation::Discourage);
}

TEST_F(TaskWorkspaceTest, QueriesFilterByTypeSourceParentAndOpenness) {
  const TaskId d = w.deliver("p3", "p8");
  const TaskId get = w.proceed("p3", d);
  const TaskId lone = w.proceed("p1");
  w.dtw.set_status(lone, TaskStatus::Failed);
  EXPECT_EQ(w.dtw.query({.type = "ProceedTo"}).size(), 2U);
  EXPECT_EQ(w.dtw.query({.type = "ProceedTo", .open_only = true}).front().id, get);
  EXPECT_EQ(w.dtw.query({.source = w.sources.obey}).front().id, d);
  EXPECT_EQ(w.dtw.query().size(), 3U);
}

TEST_F(TaskWorkspaceTest, EventsComeInChangeOrderWithSequenceNumbers) {
  auto sub = record();
  const TaskId a = w.dtw.add(w.sources.survive, {"Avoid", {}, {}});
  w.dtw.recommend(w.sources.survive, a, Recommendation::Recommend);
  w.dtw.set_status(a, TaskStatus::Active);
  w.dtw.remove(a);
  EXPECT_THAT(events, ElementsAre(Recorded{TaskEventKind::Added, 1}, Recorded{TaskEventKind::RecommendationChanged, 1},
                                  Recorded{TaskEventKind::StatusChanged, 1}, Recorded{TaskEventKind::Removed, 1}));
  EXPECT_THAT(sequences, ElementsAre(1, 2, 3, 4));
}

TEST_F(TaskWorkspaceTest, FiltersSelectByTypeSubtreeAndKind) {
  const TaskId d = w.deliver("p3", "p8");
  auto by_subtree = record({.subtree = d});
  std::vector<std::uint64_t> typed;
  auto by_type = w.dtw.subscribe({.type = "Avoid", .kinds = {TaskEventKind::Added}},
                                 [&](const TaskEvent& e) { typed.push_back(e.task.id.value); });
  const TaskId get = w.proceed("p3", d);
  const TaskId grand = w.dtw.add(w.sources.navigate, {"Goto", {{"target", Vec2{1, 2}}}, get});
  const TaskId a = w.dtw.add(w.sources.survive, {"Avoid", {}, {}});
  w.dtw.set_status(a, TaskStatus::Active);
  w.dtw.set_status(d, TaskStatus::Active);
  EXPECT_THAT(events,
              ElementsAre(Recorded{TaskEventKind::Added, get.value}, Recorded{TaskEventKind::Added, grand.value},
                          Recorded{TaskEventKind::StatusChanged, d.value}));
  EXPECT_THAT(typed, ElementsAre(a.value));
}

TEST_F(TaskWorkspaceTest, ChangesMadeByAListenerAreDeliveredAfterTheCurrentEvent) {
  std::vector<std::string> order;
  auto reactor = w.dtw.subscribe({.type = "Deliver-Message", .kinds = {TaskEventKind::Added}}, [&](const TaskEvent& e) {
    order.push_back("reactor sees added " + std::to_string(e.task.id.value));
    w.proceed("p3", e.task.id);
    order.push_back("reactor done");
  });
  auto observer = w.dtw.subscribe({.kinds = {TaskEventKind::Added}}, [&](const TaskEvent& e) {
    order.push_back("observer sees added " + std::to_string(e.task.id.value));
  });
  w.deliver("p3", "p8");
  EXPECT_THAT(order,
              ElementsAre("reactor sees added 1", "reactor done", "observer sees added 1", "observer sees added 2"));
}

TEST_F(TaskWorkspaceTest, AResetSubscriptionHearsNoMore) {
  auto sub = record();
  w.proceed("p1");
  sub.reset();
  EXPECT_FALSE(sub.active());
  w.proceed("p2");
  EXPECT_EQ(events.size(), 1U);
}

TEST(TaskWorkspaceLifetime, ASubscriptionMayOutliveItsWorkspace) {
  Subscription sub;
  {
    testing::Workspace w;
    sub = w.dtw.subscribe({}, [](const TaskEvent&) {});
    EXPECT_TRUE(sub.active());
  }
  sub.reset();
  EXPECT_FALSE(sub.active());
}

TEST_F(TaskWorkspaceTest, AThrowingListenerDoesNotStopLaterDeliveries) {
  bool first = true;
  auto thrower = w.dtw.subscribe({}, [&](const TaskEvent&) {
    if (std::exchange(first, false)) throw std::runtime_error("listener failed");
  });
  EXPECT_THROW(w.proceed("p1"), std::runtime_error);
  auto sub = record();
  w.proceed("p2");
  EXPECT_THAT(events, ElementsAre(Recorded{TaskEventKind::Added, 2}));
}

TEST_F(TaskWorkspaceTest, ProgressIsClampedAndSilent) {
  const TaskId p = w.proceed("p1");
  auto sub = record();
  w.dtw.set_progress(p, 1.7);
  EXPECT_DOUBLE_EQ(w.dtw.find(p)->progress, 1.0);
  EXPECT_TRUE(events.empty());
}

}  // namespace
}  // namespace mba
