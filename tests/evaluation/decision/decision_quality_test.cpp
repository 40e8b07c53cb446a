// The decision-quality suite of docs/EVALUATION.md on its fixed set: 20
// generated scenarios (seeds 1 to 20, the office and the lab in turn), each
// run with the planner on and off, against the targets. Minutes long, so a
// test of its own (ctest labels evaluation and decision).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "evaluation/case_sets.hpp"
#include "evaluation/eval_report.hpp"
#include "evaluation/eval_runner.hpp"
#include "evaluation/targets.hpp"
#include "scenario/scenario_file.hpp"
#include "temp_dir.hpp"

namespace mba::evaluation {
namespace {

TEST(DecisionQuality, FixedTwentyScenarios) {
  const test::TempDir dir{"mba-decision-quality"};
  std::vector<PlaceDistances> maps;
  maps.emplace_back(MBA_SOURCE_DIR "/maps/office.waypoints.yaml");
  maps.emplace_back(MBA_SOURCE_DIR "/maps/lab.waypoints.yaml");
  const auto cases = generated_cases(20, 1, maps, dir / "scenarios");
  ASSERT_EQ(cases.size(), 20U);
  const auto results = run_evaluation(cases, {.out = dir / "runs", .jobs = 2});
  const Totals totals = totals_of(results);
  const Verdict verdict = check_targets(results);
  std::cout << results_table(results) << totals_block(totals, verdict);

  // Each target, with its numbers; and each scenario that misses one.
  for (const auto& target : verdict.targets) EXPECT_TRUE(target.met) << target.name << ": " << target.detail;
  for (const auto& v : verdict.violations) ADD_FAILURE() << v.scenario << ": " << v.what << ": " << v.numbers;
  EXPECT_GE(totals.on.guards_kept, kGuardShareTarget * totals.oracle_guards)
      << totals.on.guards_kept << " Guards kept of the oracle's " << totals.oracle_guards;
  EXPECT_EQ(totals.on.deliveries_done, totals.on.deliveries_total);
  EXPECT_EQ(totals.on.collisions, 0);
}

}  // namespace
}  // namespace mba::evaluation

namespace mba::evaluation {
namespace {

// The hardest scenarios of the 300 of docs/PERFORMANCE.md (seeds never used
// while developing), kept as files: each run on its own seed with the
// planner on and off, and every target met on each of them.
TEST(DecisionQuality, TheHardestScenarios) {
  const std::filesystem::path folder = MBA_SOURCE_DIR "/tests/evaluation/hard";
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(folder))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::ranges::sort(files);
  ASSERT_EQ(files.size(), 20U) << "tests/evaluation/hard keeps 20 scenarios";
  std::vector<EvalCase> cases;
  for (const auto& file : files) {
    const ScenarioSpec spec = load_scenario(file);
    cases.push_back(make_case(spec.name, spec, std::nullopt, PlaceDistances{spec.waypoints}));
  }
  const test::TempDir dir{"mba-decision-hardest"};
  const auto results = run_evaluation(cases, {.out = dir, .jobs = 2});
  const Verdict verdict = check_targets(results);
  std::cout << results_table(results) << totals_block(totals_of(results), verdict);
  for (const auto& target : verdict.targets) EXPECT_TRUE(target.met) << target.name << ": " << target.detail;
  for (const auto& v : verdict.violations) ADD_FAILURE() << v.scenario << ": " << v.what << ": " << v.numbers;
}

}  // namespace
}  // namespace mba::evaluation
