#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "io/file_error.hpp"
#include "scenario/scenario_file.hpp"
#include "scenario/scenario_runner.hpp"
#include "temp_dir.hpp"
#include "viz/render.hpp"
#include "viz/run_record.hpp"

namespace mba::viz {
namespace {

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Well-formed enough to check without an XML library: one root, every
// element closed or self-closed, in order. (A hand scan: std::regex
// recurses on long attributes, and a map's outline is one.)
void expect_well_formed_svg(const std::string& svg) {
  ASSERT_EQ(svg.rfind("<?xml version=\"1.0\"", 0), 0U);
  std::vector<std::string> open;
  std::size_t roots = 0;
  for (std::size_t at = svg.find('<', svg.find("?>")); at != std::string::npos; at = svg.find('<', at + 1)) {
    const std::size_t end = svg.find('>', at);
    ASSERT_NE(end, std::string::npos) << "unterminated tag at " << at;
    const bool closing = svg[at + 1] == '/';
    const bool self_closing = svg[end - 1] == '/';
    const std::size_t name_start = at + (closing ? 2 : 1);
    const std::string name = svg.substr(name_start, svg.find_first_of(" />", name_start) - name_start);
    if (closing) {
      ASSERT_FALSE(open.empty()) << "closing " << name << " with nothing open";
      ASSERT_EQ(open.back(), name);
      open.pop_back();
    } else if (!self_closing) {
      if (open.empty()) ++roots;
      open.push_back(name);
    }
    at = end;
  }
  EXPECT_TRUE(open.empty()) << open.size() << " elements left open";
  EXPECT_EQ(roots, 1U);
}

// The points of the polylines drawn in `stroke`-other colours than `skip`.
std::size_t polyline_points(const std::string& svg, const std::string& skip) {
  std::size_t points = 0;
  const std::string start = "<polyline fill=\"none\" points=\"";
  for (std::size_t at = svg.find(start); at != std::string::npos; at = svg.find(start, at + 1)) {
    const std::size_t from = at + start.size();
    const std::size_t to = svg.find('"', from);
    const std::size_t stroke = svg.find("stroke=\"", to);
    if (svg.compare(stroke + 8, skip.size(), skip) == 0) continue;
    points += count(svg.substr(from, to - from), ",");
  }
  return points;
}

class Pictures : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One folder per process: ctest runs these tests in parallel processes.
    folder_ = new test::TempDir{"mba-viz-trial1"};
    dir_ = folder_->path();
    RunOptions options;
    options.out = dir_;
    options.png = true;
    (void)run_scenario(load_scenario(MBA_SOURCE_DIR "/scenarios/aaai/trial1.yaml"), options);
  }
  static std::vector<nlohmann::json> events() {
    std::vector<nlohmann::json> list;
    std::istringstream in(read(dir_ / "events.jsonl"));
    for (std::string line; std::getline(in, line);) list.push_back(nlohmann::json::parse(line));
    return list;
  }
  static void TearDownTestSuite() {
    delete folder_;
    folder_ = nullptr;
  }
  static test::TempDir* folder_;  // the run's, for all the suite's tests
  static std::filesystem::path dir_;
};

test::TempDir* Pictures::folder_ = nullptr;
std::filesystem::path Pictures::dir_;

TEST_F(Pictures, BothAreWellFormedSvg) {
  expect_well_formed_svg(read(dir_ / "map.svg"));
  expect_well_formed_svg(read(dir_ / "timeline.svg"));
}

TEST_F(Pictures, TheMapHasThePathOfTheWholeRunAndItsPlaces) {
  const std::string svg = read(dir_ / "map.svg");
  std::size_t poses = 0;
  for (const auto& e : events()) poses += e["event"] == "pose" ? 1 : 0;
  ASSERT_GT(poses, 600U) << "a pose a second over 11 minutes";
  // Every pose is a point of the path's polylines (runs share their joins);
  // grey ones are the people's.
  EXPECT_GE(polyline_points(svg, "#888888"), poses);
  for (const char* text : {">p1<", ">p6<", ">p8<", ">dock<", "Guard: area", "Deliver-Message: from",
                           "Deliver-Message: to", "Wander", "Goto"}) {
    EXPECT_NE(svg.find(text), std::string::npos) << text;
  }
}

TEST_F(Pictures, TheTimelineHasALaneForEveryTaskTheTraceShows) {
  const std::string svg = read(dir_ / "timeline.svg");
  std::size_t lanes = 0;
  for (const auto& e : events()) {
    if (e["event"] != "task_added" || e["in_trace"] != true) continue;
    ++lanes;
    const std::string label = e["label"].get<std::string>() + " #" + std::to_string(e["task"].get<int>());
    EXPECT_NE(svg.find(">" + label + "<"), std::string::npos) << label;
  }
  EXPECT_GE(lanes, 10U);
  for (const char* tick : {">00:00<", ">05:00<", ">10:00<"}) EXPECT_NE(svg.find(tick), std::string::npos) << tick;
}

TEST_F(Pictures, RenderingTwiceGivesIdenticalFiles) {
  const std::string map = read(dir_ / "map.svg");
  const std::string timeline = read(dir_ / "timeline.svg");
  const std::string png = read(dir_ / "map.png");
  render_run(dir_, true);
  EXPECT_EQ(read(dir_ / "map.svg"), map);
  EXPECT_EQ(read(dir_ / "timeline.svg"), timeline);
  EXPECT_EQ(read(dir_ / "map.png"), png);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

TEST(RunRecord, IntervalsFollowTheEvents) {
  const test::TempDir dir{"mba-viz"};
  const auto file = dir / "events.jsonl";
  std::ofstream(file) << R"json({"t":0,"event":"run","scenario":"s","map":"/m.yaml","waypoints":{"p1":[1,2]}}
{"t":1,"event":"task_added","task":1,"type":"ProceedTo","source":"Select Task","params":{"destination":{"waypoint":"p1"}},"label":"P(ST/p1)","in_trace":true}
{"t":1,"event":"task_added","task":2,"type":"Goto","source":"Navigate","params":{},"parent":1,"label":"G2(N)","in_trace":false}
{"t":2,"event":"selection","selected":[1,2],"deselected":[]}
{"t":2,"event":"activation","behavior":"Goto","task":2,"active":true}
{"t":3,"event":"exploitation","behavior":"Goto","exploited":true}
{"t":4,"event":"exploitation","behavior":"Goto","exploited":false}
{"t":5,"event":"activation","behavior":"Goto","task":2,"active":false}
{"t":6,"event":"task_status","task":1,"type":"ProceedTo","source":"Select Task","status":"succeeded","previous":"active"}
{"t":7,"event":"pose","x":1,"y":2,"theta":0}
)json";
  const RunRecord r = read_run(file);
  ASSERT_EQ(r.tasks.size(), 2U);
  const TaskLane& p = r.tasks[0];
  EXPECT_EQ(p.label, "P(ST/p1)");
  EXPECT_DOUBLE_EQ(p.present.from, 1.0);
  EXPECT_DOUBLE_EQ(p.present.to, 6.0);
  ASSERT_EQ(p.activated.size(), 1U) << "its Goto leg's activation shows on its lane";
  EXPECT_DOUBLE_EQ(p.activated[0].to, 5.0);
  ASSERT_EQ(p.exploited.size(), 1U);
  EXPECT_DOUBLE_EQ(p.exploited[0].from, 3.0);
  EXPECT_DOUBLE_EQ(p.exploited[0].to, 4.0);
  EXPECT_FALSE(r.tasks[1].in_trace);
  EXPECT_EQ(r.path.size(), 1U);
  EXPECT_DOUBLE_EQ(r.end, 7.0);
}

TEST(RunRecord, RefusesWhatIsNotARunsLog) {
  const test::TempDir dir{"mba-viz"};
  const auto file = dir / "bad.jsonl";
  std::ofstream(file) << "{\"t\":0,\"event\":\"pose\",\"x\":1,\"y\":2,\"theta\":0}\nnot json\n";
  try {
    (void)read_run(file);
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string{e.what()}.find(":2: not an MBA event"), std::string::npos) << e.what();
  }
  std::ofstream(file) << "{\"t\":0,\"event\":\"pose\",\"x\":1,\"y\":2,\"theta\":0}\n";
  EXPECT_THROW((void)read_run(file), FileError);
}

// A task id that is not a whole number (here one too large for any integer,
// which the fuzzer found) is refused with its line, not converted.
TEST(RunRecord, RefusesATaskIdThatIsNotAWholeNumber) {
  const test::TempDir dir{"mba-viz"};
  const auto file = dir / "bad_id.jsonl";
  for (const char* id : {"1e111", "-3", "2.5", "\"7\""}) {
    std::ofstream(file) << "{\"t\":0,\"event\":\"run\",\"map\":\"m.yaml\",\"waypoints\":{}}\n"
                        << "{\"t\":1,\"event\":\"task_removed\",\"task\":" << id << "}\n";
    try {
      (void)read_run(file);
      ADD_FAILURE() << id << " was accepted";
    } catch (const FileError& e) {
      EXPECT_NE(std::string{e.what()}.find(":2: not an MBA event"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace mba::viz
