#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <stop_token>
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
  // Ends the evaluation early (SIGINT or SIGTERM): the runs under way stop
  // (their planner calls too) and no more are started.
  std::stop_token stop;
};

// An evaluation `stop` ended before its last run. The runs finished are in
// their folders, and --reuse resumes from them; a stopped run is not taken
// again (its summary says "stopped").
struct EvaluationStopped : std::runtime_error {
  EvaluationStopped(std::size_t done, std::size_t total);
  std::size_t done;
  std::size_t total;
};

// Runs every case with the planner on and off. Runs are in simulated time
// and share nothing, so the results are the same for any number of jobs
// (but for wall times); they come back in the cases' order. The first
// exception a run throws is rethrown once the other runs under way end;
// EvaluationStopped when `stop` came first.
[[nodiscard]] std::vector<CaseResult> run_evaluation(const std::vector<EvalCase>& cases, const EvalOptions& options);

}  // namespace mba::evaluation
