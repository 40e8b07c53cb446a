#pragma once

#include <memory>
#include <vector>

#include "core/behavior_layer.hpp"
#include "core/clock.hpp"
#include "core/motivation_host.hpp"
#include "motivations/plan_motivation.hpp"
#include "motivations/request_inbox.hpp"
#include "planner/planner_factory.hpp"
#include "scenario/run_world.hpp"
#include "scenario/scenario_runner.hpp"
#include "scenario/scenario_spec.hpp"

namespace mba {

// A run's decision layer, made from the scenario: the DTW and its registries,
// the motivations and behaviors its architecture names (with their checked
// settings), SNOW and subsumption. Stays where it is made: its parts refer to
// one another and to `world`, which must outlive it.
class RunArchitecture {
 public:
  RunArchitecture(const ScenarioSpec& spec, const RunWorld& world, const RunOptions& options, std::uint64_t seed);
  RunArchitecture(const RunArchitecture&) = delete;
  RunArchitecture& operator=(const RunArchitecture&) = delete;

  [[nodiscard]] ManualClock& clock() { return clock_; }
  [[nodiscard]] TaskWorkspace& workspace() { return workspace_; }
  [[nodiscard]] PerceptBuffer& percepts() { return percepts_; }
  [[nodiscard]] RequestInbox& inbox() { return inbox_; }
  [[nodiscard]] BehaviorLayer& layer() { return *layer_; }
  [[nodiscard]] std::vector<std::unique_ptr<MotivationHost>>& hosts() { return hosts_; }
  // The Plan motivation, when the architecture has one.
  [[nodiscard]] PlanMotivation* plan() const { return plan_; }

 private:
  void make_motivations(const ScenarioSpec& spec, const RunOptions& options);
  void make_behaviors(const ScenarioSpec& spec, std::uint64_t seed);

  TaskTypeRegistry types_;
  SourceRegistry sources_;
  ManualClock clock_;
  TaskWorkspace workspace_{types_, sources_, clock_};
  PerceptBuffer percepts_;
  RequestInbox inbox_;  // requests as they arrive, for Obey; made before the hosts, so that it outlives them
  planner::EngineRegistry engines_;
  MotivationRegistry motivation_registry_;
  BehaviorRegistry behavior_registry_;
  std::vector<std::unique_ptr<MotivationHost>> hosts_;
  PlanMotivation* plan_ = nullptr;
  SystemKnowHow snow_;
  std::unique_ptr<BehaviorLayer> layer_;
};

}  // namespace mba
