#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/selection.hpp"
#include "fixture.hpp"

namespace mba {
namespace {

// The whole truth table of the rule over the sign of each class's sum;
// docs/SELECTION.md prints the same table.
struct Row {
  int rational;
  int instinctual;
  bool selected;
};

// CTest's names carry the parameter as printed: the row, not bytes.
void PrintTo(const Row& row, std::ostream* out) {
  *out << "rational " << row.rational << ", instinctual " << row.instinctual << (row.selected ? ": selected" : ": not");
}

class SelectionRule : public ::testing::TestWithParam<Row> {};

TEST_P(SelectionRule, FollowsTheTable) {
  const Row row = GetParam();
  EXPECT_EQ(is_selected({row.rational, row.instinctual}), row.selected)
      << "rational " << row.rational << ", instinctual " << row.instinctual;
}

INSTANTIATE_TEST_SUITE_P(TruthTable, SelectionRule,
                         ::testing::Values(Row{+1, +1, true}, Row{+1, 0, true},
                                           Row{+1, -1, true},                                      // rational for: wins
                                           Row{0, +1, true}, Row{0, 0, false}, Row{0, -1, false},  // no rational say
                                           Row{-1, +1, false}, Row{-1, 0, false}, Row{-1, -1, false}, Row{+2, -5, true},
                                           Row{-2, +5, false}),
                         [](const auto& param) { return "row" + std::to_string(param.index); });

// Ties among sources of one class, built from real recommendations.
class SelectionTies : public ::testing::Test {
 protected:
  testing::Workspace w;
  TaskId task = w.proceed("p3");
  void rec(SourceId s, Recommendation r) { w.dtw.recommend(s, task, r); }
  bool selected() const { return is_selected(desirability_of(w.dtw.recommendations(task), w.sources.registry)); }
};

TEST_F(SelectionTies, NoRecommendationAtAllIsNotSelected) { EXPECT_FALSE(selected()); }

TEST_F(SelectionTies, ARationalTieDefersToInstinct) {
  rec(w.sources.navigate, Recommendation::Recommend);
  rec(w.sources.plan, Recommendation::Discourage);
  EXPECT_FALSE(selected());
  rec(w.sources.select_task, Recommendation::Recommend);
  EXPECT_TRUE(selected());
  rec(w.sources.explore, Recommendation::Discourage);
  EXPECT_FALSE(selected()) << "instinctual tie: not more desirable than undesirable";
}

TEST_F(SelectionTies, OneRationalVoiceOverridesEveryInstinct) {
  rec(w.sources.select_task, Recommendation::Recommend);
  rec(w.sources.obey, Recommendation::Recommend);
  rec(w.sources.survive, Recommendation::Recommend);
  rec(w.sources.plan, Recommendation::Discourage);
  EXPECT_FALSE(selected());
  EXPECT_EQ(desirability_of(w.dtw.recommendations(task), w.sources.registry).instinctual, 3);
}

TEST(SelectTasks, PicksOpenSelectedTasksInIdOrder) {
  testing::Workspace w;
  const TaskId a = w.proceed("p1");
  const TaskId b = w.proceed("p2");
  const TaskId c = w.proceed("p3");
  const TaskId d = w.proceed("p4");
  for (TaskId t : {a, b, c, d}) w.dtw.recommend(w.sources.select_task, t, Recommendation::Recommend);
  w.dtw.recommend(w.sources.plan, b, Recommendation::Discourage);
  w.dtw.set_status(d, TaskStatus::Succeeded);
  std::vector<TaskId> ids;
  for (const Task& t : select_tasks(w.dtw)) ids.push_back(t.id);
  EXPECT_THAT(ids, ::testing::ElementsAre(a, c));
}

}  // namespace
}  // namespace mba
