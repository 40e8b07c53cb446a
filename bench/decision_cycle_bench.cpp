// One full decision cycle: seven motivations tick (each re-issuing the
// recommendations of its own tasks, as a steady state does), then Selection,
// SNOW, six behaviors and subsumption. docs/PERFORMANCE.md has the figures.
#include <benchmark/benchmark.h>

#include <memory>

#include "core/behavior_layer.hpp"
#include "core/motivation.hpp"
#include "scenario/architecture_spec.hpp"

namespace mba {
namespace {

class Steady final : public Behavior {
 public:
  explicit Steady(double speed) : speed_(speed) {}
  BehaviorOutput compute(const Percepts&, TimePoint) override { return {MotorCommand{speed_, 0.0}, {}, {}}; }

 private:
  double speed_;
};

// Recommends the tasks it submitted; a third of them discouraged.
class Recommender final : public Motivation {
 public:
  Recommender(SourceKind kind, std::vector<TaskId> tasks) : kind_(kind), tasks_(std::move(tasks)) {}
  SourceKind kind() const override { return kind_; }
  Duration period() const override { return seconds(0.1); }
  void tick(MotivationContext& c) override {
    for (std::size_t i = 0; i < tasks_.size(); ++i) {
      c.recommend(tasks_[i], i % 3 == 2 ? Recommendation::Discourage : Recommendation::Recommend);
    }
  }

 private:
  SourceKind kind_;
  std::vector<TaskId> tasks_;
};

// The paper's robot's parts (paper_architecture()), each motivation a
// Recommender of its own tasks and each behavior a Steady: the cost of the
// cycle itself, with as many parts as the paper's robot has.
struct Architecture {
  explicit Architecture(std::size_t task_count) {
    const auto& behaviors = parts.behaviors;
    for (const auto& b : behaviors) types.add({b, b, {}, true, {}});
    // The paper's two rational sources, Navigate and Plan, are its last two.
    for (std::size_t i = 0; i < parts.motivations.size(); ++i) {
      const bool rational = i + 2 >= parts.motivations.size();
      ids.push_back(sources.add(
          {parts.motivations[i], parts.motivations[i], rational ? SourceKind::Rational : SourceKind::Instinctual}));
    }
    std::vector<std::vector<TaskId>> owned(ids.size());
    for (std::size_t t = 0; t < task_count; ++t) {
      const std::size_t s = t % ids.size();
      owned[s].push_back(workspace.add(ids[s], {behaviors[t % behaviors.size()], {}, {}}));
    }
    for (std::size_t s = 0; s < ids.size(); ++s) {
      motivations.push_back(std::make_unique<Recommender>(sources.info(ids[s]).kind, owned[s]));
    }
    for (const auto& b : behaviors) {
      snow.bind(b, b);
      layer.add_behavior(b, std::make_unique<Steady>(0.1));
    }
  }

  void cycle() {
    for (std::size_t s = 0; s < motivations.size(); ++s) {
      MotivationContext context{workspace, ids[s], percepts, clock.now()};
      motivations[s]->tick(context);
    }
    benchmark::DoNotOptimize(layer.cycle(percepts, clock.now()));
  }

  const ArchitectureSpec parts = paper_architecture();
  TaskTypeRegistry types;
  SourceRegistry sources;
  std::vector<SourceId> ids;
  ManualClock clock;
  TaskWorkspace workspace{types, sources, clock};
  SystemKnowHow snow;
  BehaviorLayer layer{workspace, snow, std::make_unique<SubsumptionArbiter>(parts.order)};
  std::vector<std::unique_ptr<Motivation>> motivations;
  Percepts percepts;
};

void BM_DecisionCycle(benchmark::State& state) {
  Architecture architecture{static_cast<std::size_t>(state.range(0))};
  architecture.cycle();  // first recommendations and activations
  for (auto _ : state) architecture.cycle();
  state.SetComplexityN(state.range(0));
}

BENCHMARK(BM_DecisionCycle)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Complexity(benchmark::oN);

}  // namespace
}  // namespace mba
