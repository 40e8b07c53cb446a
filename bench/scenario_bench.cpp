// The wall time of a whole run: the paper's trial 1 for 30 simulated
// minutes, with the laser and the localizer on, everything written to disk.
// docs/PERFORMANCE.md has the figures and the target.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "scenario/scenario_file.hpp"
#include "scenario/scenario_runner.hpp"

namespace mba {
namespace {

void BM_Trial1ThirtyMinutes(benchmark::State& state) {
  ScenarioSpec spec = load_scenario(MBA_SOURCE_DIR "/scenarios/aaai/trial1.yaml");
  spec.end_when_idle = false;  // the full 30 minutes
  spec.duration = at_seconds(30 * 60);
  RunOptions options;
  options.out = std::filesystem::temp_directory_path() / "mba_bench_trial1";
  for (auto _ : state) benchmark::DoNotOptimize(run_scenario(spec, options));
  state.counters["simulated_s"] = 30 * 60;
}
BENCHMARK(BM_Trial1ThirtyMinutes)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace mba
