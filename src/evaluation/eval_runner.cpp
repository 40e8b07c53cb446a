#include "evaluation/eval_runner.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <atomic>

#include <exception>
#include <fstream>
#include <mutex>
#include <optional>
#include <thread>

#include "scenario/scenario_runner.hpp"

namespace mba::evaluation {

EvaluationStopped::EvaluationStopped(std::size_t done_runs, std::size_t total_runs)
    : std::runtime_error(fmt::format("stopped by a signal after {} of {} runs", done_runs, total_runs)),
      done(done_runs),
      total(total_runs) {}

namespace {

// A run's summary from an earlier evaluation, when it finished.
std::optional<nlohmann::json> finished_before(const std::filesystem::path& summary_file) {
  if (!std::filesystem::is_regular_file(summary_file)) return std::nullopt;
  nlohmann::json summary = nlohmann::json::parse(std::ifstream(summary_file), nullptr, false);
  if (summary.is_discarded() || summary.value("stopped", false)) return std::nullopt;
  return summary;
}

}  // namespace

std::vector<CaseResult> run_evaluation(const std::vector<EvalCase>& cases, const EvalOptions& options) {
  std::vector<CaseResult> results;
  for (const auto& c : cases) results.push_back({c, {}, {}});
  const std::size_t total = 2 * cases.size();
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;  // guards done, error and the progress callback
  std::size_t done = 0;
  std::exception_ptr error;

  // Run i is case i / 2, with the planner on for even i: each worker takes
  // the next run not yet taken, so a slow run does not hold the others up.
  const auto work = [&] {
    for (std::size_t i = next++; i < total && !stop && !options.stop.stop_requested(); i = next++) {
      const EvalCase& c = cases[i / 2];
      const bool planner = i % 2 == 0;
      try {
        RunOptions run;
        run.out = options.out / c.name / (planner ? "planner-on" : "planner-off");
        run.seed = c.seed;
        run.stop = options.stop;
        std::optional<nlohmann::json> summary;
        if (options.reuse) summary = finished_before(run.out / "summary.json");
        if (!summary) {
          ScenarioSpec switched = c.spec;
          set_planner(switched, planner);
          summary = run_scenario(switched, run).summary;
        }
        if (summary->value("stopped", false)) break;
        const RunTally tally = tally_run(*summary, c.excluded);
        std::lock_guard lock{mutex};
        (planner ? results[i / 2].on : results[i / 2].off) = tally;
        ++done;
        if (options.on_run) options.on_run({done, total, c, planner, tally});
      } catch (...) {
        std::lock_guard lock{mutex};
        if (!error) error = std::current_exception();
        stop = true;
      }
    }
  };
  const int jobs = std::clamp(options.jobs, 1, static_cast<int>(std::max<std::size_t>(total, 1)));
  std::vector<std::thread> workers;
  for (int j = 1; j < jobs; ++j) workers.emplace_back(work);
  work();
  for (auto& w : workers) w.join();
  if (error) std::rethrow_exception(error);
  if (done < total && options.stop.stop_requested()) throw EvaluationStopped(done, total);
  return results;
}

}  // namespace mba::evaluation
