#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <stop_token>

#include "evaluation/case_sets.hpp"
#include "evaluation/eval_runner.hpp"
#include "temp_dir.hpp"

namespace mba::evaluation {
namespace {

std::vector<EvalCase> one_case(const std::filesystem::path& dir) {
  std::vector<PlaceDistances> maps;
  maps.emplace_back(MBA_SOURCE_DIR "/maps/office.waypoints.yaml");
  return generated_cases(1, 1, maps, dir / "scenarios");
}

nlohmann::json read_json(const std::filesystem::path& file) { return nlohmann::json::parse(std::ifstream(file)); }

TEST(EvalRunner, AStopBeforeTheFirstRunEndsTheEvaluationWithNothingRun) {
  const test::TempDir dir{"mba-eval-stopped"};
  std::stop_source stop;
  stop.request_stop();
  try {
    (void)run_evaluation(one_case(dir), {.out = dir / "runs", .jobs = 2, .stop = stop.get_token()});
    FAIL() << "a stopped evaluation returned results";
  } catch (const EvaluationStopped& e) {
    EXPECT_EQ(e.done, 0U);
    EXPECT_EQ(e.total, 2U);
    EXPECT_STREQ(e.what(), "stopped by a signal after 0 of 2 runs");
  }
}

// A run a signal cut short wrote its summary with "stopped": --reuse runs
// it again, and takes a finished one as it is.
TEST(EvalRunner, ReuseRunsAStoppedRunAgainAndTakesAFinishedOne) {
  const test::TempDir dir{"mba-eval-reuse"};
  const auto cases = one_case(dir);
  const auto on = dir / "runs" / cases.front().name / "planner-on" / "summary.json";
  const auto off = dir / "runs" / cases.front().name / "planner-off" / "summary.json";
  (void)run_evaluation(cases, {.out = dir / "runs", .jobs = 1});
  nlohmann::json finished = read_json(off);
  finished["wall_time_s"] = 1234.5;  // a mark only the file has
  std::ofstream(off) << finished.dump();
  nlohmann::json stopped = read_json(on);
  stopped["stopped"] = true;
  stopped["wall_time_s"] = 1234.5;
  std::ofstream(on) << stopped.dump();

  const auto results = run_evaluation(cases, {.out = dir / "runs", .jobs = 1, .reuse = true});
  ASSERT_EQ(results.size(), 1U);
  EXPECT_DOUBLE_EQ(results.front().off.wall_time_s, 1234.5);
  EXPECT_NE(results.front().on.wall_time_s, 1234.5);
  EXPECT_FALSE(read_json(on)["stopped"].get<bool>());
}

}  // namespace
}  // namespace mba::evaluation
