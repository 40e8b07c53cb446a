#include "scenario/run_architecture.hpp"

#include <string>

#include "behaviors/standard_behaviors.hpp"
#include "core/arbitration.hpp"
#include "motivations/framework_tasks.hpp"
#include "motivations/standard_motivations.hpp"
#include "net/participant_on_demand.hpp"
#include "net/remote_planner.hpp"
#include "scenario/part_settings.hpp"

namespace mba {

namespace {

TaskTypeRegistry task_types(const app::Application& application) {
  TaskTypeRegistry types;
  tasks::register_tasks(types, application);
  return types;
}

nlohmann::json settings_for(const nlohmann::json& all, const std::string& name) {
  const auto it = all.find(name);
  // What is not a map reaches the part's Settings, which refuse it.
  return it != all.end() ? *it : nlohmann::json::object();
}

}  // namespace

RunArchitecture::RunArchitecture(const ScenarioSpec& spec, const RunWorld& world, const RunOptions& options,
                                 std::uint64_t seed)
    : types_(task_types(world.application)) {
  // The engines Plan may name: the planner module's, and one it cannot
  // make, a planner in another process.
  planner::register_standard_engines(engines_);
  engines_.stop_all_with(options.stop);
  engines_.add(std::string{net::kRemoteEngine}, "a planner process on the network (mba planner serve)",
               [&options](const planner::PlannerChoice&) -> std::unique_ptr<planner::Planner> {
                 if (options.participant == nullptr)
                   throw std::invalid_argument(
                       "planner 'remote' (mba planner serve, on the network) is not available in this run: it was "
                       "given no network");
                 return std::make_unique<net::RemotePlanner>(options.participant->get(), options.topic_names);
               });
  register_standard_motivations(motivation_registry_, world.model, spec.requests, &engines_, &inbox_);
  behaviors::register_standard_behaviors(behavior_registry_, world.places.map.grid);
  if (options.add_parts) {
    RunRegistries registries{behavior_registry_, motivation_registry_, engines_, world.model};
    options.add_parts(registries);
  }
  check_architecture(spec, behavior_registry_, motivation_registry_);
  make_motivations(spec, options);
  make_behaviors(spec, seed);
}

void RunArchitecture::make_motivations(const ScenarioSpec& spec, const RunOptions& options) {
  // The order they are listed in is the order they tick in when due at
  // the same instant, which keeps runs deterministic.
  // What the run offers every motivation, which a part may take or leave:
  // the robot's top speed (a Guard is given up only when not even that
  // reaches it), and, driving a robot on the network, that a part's heavy
  // work runs on a thread of its own, so that the decision cycle never
  // waits for it (the planner's calls).
  const PluginConfig offered{{"top_speed", spec.max_speed}, {"threaded", options.network_robot != nullptr}};
  for (const std::string& name : spec.architecture.motivations) {
    nlohmann::json config = settings_for(spec.motivations, name);
    // The abbreviation is the trace's setting, not the motivation's.
    std::string abbreviation = motivation_registry_.at(name).meta.abbreviation;
    if (const auto given = config.find("abbreviation"); given != config.end()) {
      if (!given->is_string())
        fail_at_setting(spec, "motivations",
                        SettingError{name, "abbreviation", name + ": setting 'abbreviation': expected text"});
      abbreviation = given->get<std::string>();
      config.erase(given);
    }
    auto motivation =
        make_part(spec, "motivations", [&] { return motivation_registry_.create(name, config, offered); });
    if (auto* plan = dynamic_cast<PlanMotivation*>(motivation.get())) plan_ = plan;
    const SourceId id = sources_.add({name, abbreviation, motivation->kind()});
    hosts_.push_back(std::make_unique<MotivationHost>(name, std::move(motivation), id, workspace_, percepts_));
  }
}

void RunArchitecture::make_behaviors(const ScenarioSpec& spec, std::uint64_t seed) {
  for (const auto& [type, behavior] : spec.architecture.snow) snow_.bind(type, behavior);
  layer_ =
      std::make_unique<BehaviorLayer>(workspace_, snow_, std::make_unique<SubsumptionArbiter>(spec.architecture.order));
  for (const std::string& name : spec.architecture.behaviors) {
    if (name == "Localize" && !spec.localization) continue;  // the sensors' setting: the true pose instead
    const nlohmann::json config = settings_for(spec.behaviors, name);
    layer_->add_behavior(name, make_part(spec, "behaviors", [&] {
                           return behavior_registry_.create(name, config, {{"seed", seed}});
                         }));
  }
}

}  // namespace mba
