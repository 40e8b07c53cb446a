// `mba compare SCENARIO`: the same scenario with and without the planner,
// side by side, which is the paper's point of comparing trials 1 and 2.
#include <fmt/format.h>

#include <memory>

#include "commands.hpp"
#include "geometry/mission_time.hpp"
#include "scenario/scenario_file.hpp"
#include "scenario/scenario_runner.hpp"

namespace mba::cli {
namespace {

struct CompareOptions {
  std::string scenario;
  std::string out;
  std::optional<std::uint64_t> seed;
};

struct Tally {
  int tasks = 0;
  int completed = 0;
  int timed = 0;  // tasks with a time to keep (Guards)
  int on_time = 0;
  double distance = 0.0;
  double time = 0.0;
  int calls = 0;
};

Tally tally(const nlohmann::json& s) {
  Tally t;
  for (const auto& task : s["tasks"]) {
    ++t.tasks;
    t.completed += task["status"] == "completed" ? 1 : 0;
    if (!task["on_time"].is_null()) {
      ++t.timed;
      t.on_time += task["on_time"].get<bool>() ? 1 : 0;
    }
  }
  t.distance = s["distance_m"].get<double>();
  t.time = s["sim_time_s"].get<double>();
  t.calls = s["planner"]["calls"].get<int>();
  return t;
}

int compare(const CompareOptions& o) {
  const ScenarioSpec spec = load_scenario(o.scenario);
  const std::filesystem::path out =
      o.out.empty() ? std::filesystem::path{"runs"} / (spec.name + "-compare") : std::filesystem::path{o.out};
  Tally runs[2];
  for (const bool with : {true, false}) {
    RunOptions options;
    options.out = out / (with ? "with-planner" : "without-planner");
    options.seed = o.seed;
    ScenarioSpec switched = spec;
    set_planner(switched, with);
    fmt::print(stderr, "running {} {} the planner...\n", spec.name, with ? "with" : "without");
    runs[with ? 0 : 1] = tally(run_scenario(switched, options).summary);
  }
  fmt::print("{}: {}\n", spec.name, o.scenario);
  fmt::print("{:<22} {:>16} {:>16}\n", "", "with planner", "without planner");
  const auto row = [&](const char* name, const auto& a, const auto& b) {
    fmt::print("{:<22} {:>16} {:>16}\n", name, a, b);
  };
  row("tasks completed", fmt::format("{} of {}", runs[0].completed, runs[0].tasks),
      fmt::format("{} of {}", runs[1].completed, runs[1].tasks));
  row("guards on time", fmt::format("{} of {}", runs[0].on_time, runs[0].timed),
      fmt::format("{} of {}", runs[1].on_time, runs[1].timed));
  row("distance", fmt::format("{:.1f} m", runs[0].distance), fmt::format("{:.1f} m", runs[1].distance));
  row("time", format_mm_ss(at_seconds(runs[0].time)), format_mm_ss(at_seconds(runs[1].time)));
  row("planner calls", runs[0].calls, runs[1].calls);
  fmt::print("runs in {}/with-planner and {}/without-planner\n", out.string(), out.string());
  return 0;
}

}  // namespace

void add_compare_command(CLI::App& app, int& exit_status) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand("compare", "Run a scenario with and without the planner and compare the outcomes");
  cmd->add_option("SCENARIO", o->scenario, "A scenario file (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Where the two runs go (default runs/NAME-compare)");
  cmd->add_option("--seed", o->seed, "Overrides the scenario's seed");
  cmd->callback([o, &exit_status] { exit_status = compare(*o); });
}

}  // namespace mba::cli
