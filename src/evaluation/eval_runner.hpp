#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <vector>

#include "evaluation/eval_case.hpp"
#include "evaluation/run_tally.hpp"

namespace mba::evaluation {

struct CaseResult {
  EvalCase scenario;
  RunTally on;   // with the planner
  RunTally off;  // without it
};

// One finished run, for progress reports.
struct RunProgress {
  std::size_t done = 0;  // runs finished so far, this one included
  std::size_t total = 0;
  const EvalCase& scenario;
  bool planner = false;
  const RunTally& tally;
};

struct EvalOptions {
  std::filesystem::path out;  // each run goes to out/<case>/planner-on or planner-off
  int jobs = 2;               // runs at once, each on its own thread
  // A run whose summary.json is in its folder already (an evaluation cut
  // short, run again) is taken from it, not run again.
  bool reuse = false;
  // Called after each run, one call at a time (under a lock), from the
  // thread that ran it.
  std::function<void(const RunProgress&)> on_run;
};

// Runs every case with the planner on and off. Runs are in simulated time
// and share nothing, so the results are the same for any number of jobs
// (but for wall times); they come back in the cases' order. The first
// exception a run throws is rethrown once the other runs under way end.
[[nodiscard]] std::vector<CaseResult> run_evaluation(const std::vector<EvalCase>& cases, const EvalOptions& options);

}  // namespace mba::evaluation
