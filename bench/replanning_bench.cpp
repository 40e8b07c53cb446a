// Replanning latency of the reactive engine: from an event in (a new goal)
// to a new recommendation out (the plan's first action), with the built-in
// planner on a thread as in real-time runs. The anytime improvement that
// follows is not part of the latency.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <thread>

#include "paper_problems/robot_instances.hpp"
#include "pddl/parser.hpp"
#include "planner/builtin_planner.hpp"
#include "reactive/reactive_engine.hpp"

namespace {

using namespace mba;

void wait_for_plan(reactive::ReactiveEngine& engine, const reactive::State& now) {
  while (engine.current() == nullptr) {
    engine.tick(now);
    std::this_thread::sleep_for(std::chrono::microseconds(20));
  }
}

// Office-sized problems: 8 waypoints, three deliveries for every Guard.
void BM_NewGoalToRecommendation(benchmark::State& state) {
  const int goals = static_cast<int>(state.range(0));
  const int guards = goals / 4;
  const auto seed = static_cast<std::uint32_t>(state.range(1));
  const auto inst = paper::make_robot_instance({8, goals - guards, guards, seed});
  const auto domain = pddl::load_domain(std::string(MBA_SOURCE_DIR) + "/domains/mba/domain.pddl");
  planner::BuiltinPlanner builtin;
  std::vector<reactive::Goal> all = paper::goals_of(inst.world, inst.now, inst.goals);
  const reactive::State now = paper::state_of(inst.world, inst.now);
  const reactive::Goal last = all.back();
  all.pop_back();
  const auto serves_last = [&](const reactive::ReactiveEngine& engine) {
    return std::ranges::any_of(engine.plan(), [&](const reactive::PlannedAction& a) { return a.goal == last.id; });
  };
  std::unique_ptr<reactive::ReactiveEngine> engine;
  for (auto _ : state) {
    state.PauseTiming();
    engine.reset();  // stops the improvement still running from the last round
    engine = std::make_unique<reactive::ReactiveEngine>(domain, builtin, reactive::EngineOptions{.threaded = true});
    for (const auto& g : all) engine->new_goal(g, now);
    if (!all.empty()) wait_for_plan(*engine, now);
    state.ResumeTiming();
    engine->new_goal(last, now);
    while (!serves_last(*engine)) {
      engine->tick(now);
      std::this_thread::sleep_for(std::chrono::microseconds(20));
    }
  }
}
// Arguments: goals, instance seed (three instances at the target's 16 goals).
BENCHMARK(BM_NewGoalToRecommendation)
    ->ArgNames({"goals", "seed"})
    ->Args({2, 1})
    ->Args({8, 1})
    ->Args({16, 1})
    ->Args({16, 2})
    ->Args({16, 3})
    ->Args({24, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
