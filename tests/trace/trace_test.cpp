#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "../core/fixture.hpp"
#include "trace/event_log.hpp"
#include "trace/trace_format.hpp"
#include "trace/trace_recorder.hpp"

namespace mba {
namespace {

using ::testing::ElementsAre;

TEST(TraceFormat, WritesThePapersNotation) {
  testing::Workspace w;
  const Task d = *w.dtw.find(w.deliver("p3", "p8"));
  const Task g = *w.dtw.find(
      w.dtw.add(w.sources.obey,
                {"Guard", {{"area", WaypointRef{"p6"}}, {"start", at_seconds(480)}, {"duration", seconds(200)}}, {}}));
  const Task a = *w.dtw.find(w.dtw.add(w.sources.survive, {"Avoid", {}, {}}));
  const Task p = *w.dtw.find(w.dtw.add(w.sources.plan, {"ProceedTo", {{"destination", WaypointRef{"p6"}}}, {}}));
  EXPECT_EQ(format_task(d, w.types, w.sources.registry), "D(O/p3,p8)");
  EXPECT_EQ(format_task(g, w.types, w.sources.registry), "G(O/p6)");
  EXPECT_EQ(format_task(a, w.types, w.sources.registry), "A(S)");
  EXPECT_EQ(format_task(p, w.types, w.sources.registry), "P(P/p6)");
  const std::vector<std::string> row{"A(S)", "E(E)", "G(O/p6)", "D(O/p3,p8)", "P(ST/p3)"};
  EXPECT_EQ(format_trace_row(at_seconds(252), row), "04:12  A(S), E(E), G(O/p6), D(O/p3,p8), P(ST/p3)");
}

TEST(TraceFormat, LettersAndAbbreviationsComeFromTheRegistries) {
  testing::Workspace w;
  TaskTypeRegistry types;
  types.add({"Avoid", "Av", {}, true, {}});
  SourceRegistry sources;
  sources.add({"Survive", "Sur", SourceKind::Instinctual});
  const Task a = *w.dtw.find(w.dtw.add(w.sources.survive, {"Avoid", {}, {}}));
  EXPECT_EQ(format_task(a, types, sources), "Av(Sur)");
}

class TraceRecorderTest : public ::testing::Test {
 protected:
  testing::Workspace w;
  std::vector<std::string> printed;
  TraceRecorder recorder{w.dtw, [this](const std::string& row) { printed.push_back(row); }};
};

TEST_F(TraceRecorderTest, WritesARowOnlyWhenTheSetOfTasksChanged) {
  recorder.flush(at_seconds(0));  // nothing yet: no row
  const TaskId a = w.dtw.add(w.sources.survive, {"Avoid", {}, {}});
  recorder.flush(at_seconds(0));
  w.dtw.recommend(w.sources.survive, a, Recommendation::Recommend);
  w.dtw.set_status(a, TaskStatus::Active);
  recorder.flush(at_seconds(1));  // same set
  w.clock.set(at_seconds(200));
  const TaskId p = w.proceed("p6");
  recorder.flush(at_seconds(200));
  w.dtw.modify(p, {{"destination", WaypointRef{"p3"}}});
  recorder.flush(at_seconds(252));
  w.dtw.set_status(p, TaskStatus::Succeeded);
  recorder.flush(at_seconds(300));
  EXPECT_THAT(printed, ElementsAre("00:00  A(S)", "03:20  A(S), P(ST/p6)", "04:12  A(S), P(ST/p3)", "05:00  A(S)"));
  EXPECT_EQ(recorder.rows(), printed);
}

TEST_F(TraceRecorderTest, ChangesWithinOneTickGiveOneRow) {
  const TaskId w1 = w.dtw.add(w.sources.explore, {"Wander", {}, {}});
  recorder.flush(at_seconds(0));
  w.dtw.remove(w1);
  w.proceed("p1");
  recorder.flush(at_seconds(27));
  EXPECT_THAT(printed, ElementsAre("00:00  W(E)", "00:27  P(ST/p1)"));
}

TEST(TraceRecorder, LeavesOutTypesNotInTrace) {
  testing::Workspace w;
  TaskTypeRegistry types;
  types.add({"Avoid", "A", {}, true, {}});
  types.add({"Goto", "G2", {{"target", ParamKind::Point, true, true}}, true, {}, false});
  TaskWorkspace dtw{types, w.sources.registry, w.clock};
  std::vector<std::string> printed;
  TraceRecorder recorder{dtw, [&](const std::string& row) { printed.push_back(row); }};
  dtw.add(w.sources.survive, {"Avoid", {}, {}});
  recorder.flush(at_seconds(1));
  dtw.add(w.sources.navigate, {"Goto", {{"target", Vec2{1, 2}}}, {}});
  recorder.flush(at_seconds(2));
  EXPECT_THAT(printed, ElementsAre("00:01  A(S)"));
}

TEST_F(TraceRecorderTest, ListsTasksInTheOrderTheyWereAdded) {
  w.proceed("p1");
  w.deliver("p3", "p8");
  w.dtw.add(w.sources.survive, {"Avoid", {}, {}});
  recorder.flush(at_seconds(99));
  EXPECT_THAT(printed, ElementsAre("01:39  P(ST/p1), D(O/p3,p8), A(S)"));
}

TEST_F(TraceRecorderTest, ARowShowsTheOldestTasksAndCountsTheRest) {
  const std::size_t most = TraceRecorder::kMostTasksInARow;
  std::vector<TaskId> ids;
  for (std::size_t i = 0; i < most + 8; ++i) ids.push_back(w.deliver("p3", "p8"));
  recorder.flush(at_seconds(1));
  ASSERT_EQ(printed.size(), 1U);
  std::string expected = "00:01  ";
  for (std::size_t i = 0; i < most; ++i) expected += "D(O/p3,p8), ";
  EXPECT_EQ(printed.back(), expected + "... 8 more");
  // One more done changes the count, and so the row.
  w.dtw.set_status(ids.back(), TaskStatus::Succeeded);
  recorder.flush(at_seconds(2));
  ASSERT_EQ(printed.size(), 2U);
  EXPECT_THAT(printed.back(), ::testing::EndsWith("D(O/p3,p8), ... 7 more"));
}

TEST(EventLog, WritesOneFlushedJsonLinePerEvent) {
  testing::Workspace w;
  std::ostringstream out;
  EventLog log{w.dtw, out};
  w.clock.set(at_seconds(12.5));
  const TaskId d = w.deliver("p3", "p8");
  const std::string first = out.str();
  EXPECT_EQ(std::count(first.begin(), first.end(), '\n'), 1) << "written as it happens";
  w.dtw.recommend(w.sources.plan, d, Recommendation::Discourage);
  w.dtw.set_status(d, TaskStatus::Cancelled);
  const std::vector<TaskId> selected{d};
  log.on_selection(at_seconds(13), selected, {});
  log.on_activation(at_seconds(13), "Goto", d, true);
  log.on_exploitation(at_seconds(13), "Goto", true);
  w.dtw.remove(d);

  std::vector<nlohmann::json> lines;
  std::istringstream in(out.str());
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(lines.size(), 7U);
  EXPECT_EQ(lines[0]["event"], "task_added");
  EXPECT_EQ(lines[0]["t"], 12.5);
  EXPECT_EQ(lines[0]["type"], "Deliver-Message");
  EXPECT_EQ(lines[0]["source"], "Obey");
  EXPECT_EQ(lines[0]["params"]["from"]["waypoint"], "p3");
  EXPECT_EQ(lines[1]["event"], "recommendation");
  EXPECT_EQ(lines[1]["by"], "Plan");
  EXPECT_EQ(lines[1]["value"], -1);
  EXPECT_EQ(lines[2]["status"], "cancelled");
  EXPECT_EQ(lines[2]["previous"], "pending");
  EXPECT_EQ(lines[3]["event"], "selection");
  EXPECT_EQ(lines[3]["selected"], nlohmann::json::array({1}));
  EXPECT_EQ(lines[4]["behavior"], "Goto");
  EXPECT_EQ(lines[4]["active"], true);
  EXPECT_EQ(lines[5]["event"], "exploitation");
  EXPECT_EQ(lines[6]["event"], "task_removed");
  EXPECT_EQ(lines[6]["seq"], 4);
}

TEST(EventLog, ParametersOfEveryKindBecomeJson) {
  const Parameters p{{"w", WaypointRef{"p1"}}, {"pt", Vec2{1, 2}}, {"at", at_seconds(3)},
                     {"for", seconds(4)},      {"n", 5.0},         {"s", std::string{"x"}}};
  EXPECT_EQ(
      to_json(p).dump(),
      R"({"at":{"time_s":3.0},"for":{"duration_s":4.0},"n":5.0,"pt":{"x":1.0,"y":2.0},"s":"x","w":{"waypoint":"p1"}})");
}

}  // namespace
}  // namespace mba
