// Replanning latency of the reactive engine: from an event in (a new goal)
// to a new recommendation out (the plan's first action), with the built-in
// planner on a thread as in real-time runs. The anytime improvement that
// follows is not part of the latency.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <thread>

#include "pddl/parser.hpp"
#include "planner/builtin_planner.hpp"
#include "planner/robot_domain.hpp"
#include "planner/robot_instances.hpp"
#include "reactive/reactive_engine.hpp"

namespace {

using namespace mba;

void wait_for_plan(reactive::ReactiveEngine& engine, const planner::RobotNow& now) {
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
  const auto inst = planner::make_robot_instance({8, goals - guards, guards, seed});
  const auto domain = pddl::parse_domain(planner::robot_domain_text(), "domain.pddl");
  planner::BuiltinPlanner builtin;
  std::vector<reactive::Goal> all;
  for (const auto& d : inst.goals.deliveries) all.push_back({d.name, 1, d});
  for (const auto& g : inst.goals.guards) all.push_back({g.name, 10, g});
  const reactive::Goal last = all.back();
  all.pop_back();
  const auto serves_last = [&](const reactive::ReactiveEngine& engine) {
    return std::ranges::any_of(engine.plan(), [&](const reactive::PlannedAction& a) { return a.goal == last.id; });
  };
  std::unique_ptr<reactive::ReactiveEngine> engine;
  for (auto _ : state) {
    state.PauseTiming();
    engine.reset();  // stops the improvement still running from the last round
    engine = std::make_unique<reactive::ReactiveEngine>(domain, builtin, inst.world,
                                                        reactive::EngineOptions{.threaded = true});
    for (const auto& g : all) engine->new_goal(g, inst.now);
    if (!all.empty()) wait_for_plan(*engine, inst.now);
    state.ResumeTiming();
    engine->new_goal(last, inst.now);
    while (!serves_last(*engine)) {
      engine->tick(inst.now);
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
