#include "scenario/scenario_runner.hpp"

#include <fmt/format.h>
#include <fstream>
#include <map>
#include <memory>
#include <thread>

#include "application/paper_application.hpp"
#include "behaviors/standard_behaviors.hpp"
#include "core/behavior_layer.hpp"
#include "core/motivation_host.hpp"
#include "core/simulated_scheduler.hpp"
#include "io/file_error.hpp"
#include "motivations/framework_tasks.hpp"
#include "motivations/plan_motivation.hpp"
#include "motivations/standard_motivations.hpp"
#include "net/remote_planner.hpp"
#include "scenario/decision_broadcast.hpp"
#include "scenario/latency_record.hpp"
#include "scenario/network_robot.hpp"
#include "scenario/part_settings.hpp"
#include "scenario/request_bridge.hpp"
#include "scenario/run_world.hpp"
#include "scenario/scenario_simulator.hpp"
#include "scenario/standstill_watch.hpp"
#include "scenario/task_ledger.hpp"
#include "trace/event_log.hpp"
#include "trace/trace_recorder.hpp"
#include "viz/render.hpp"

namespace mba {

namespace {

constexpr Duration kCyclePeriod = std::chrono::milliseconds(100);

nlohmann::json settings_for(const nlohmann::json& all, const std::string& name) {
  const auto it = all.find(name);
  // What is not a map reaches the part's Settings, which refuse it.
  return it != all.end() ? *it : nlohmann::json::object();
}

// Watches the robot during the period of each task that has one (a
// Guard): it is on time when the robot is at its place from the period's
// start to its end.
class PeriodWatch {
 public:
  PeriodWatch(const TaskWorkspace& workspace, const WorldModel& world) : workspace_(workspace), world_(world) {}

  void check(TimePoint now, Vec2 robot) {
    for (const app::TaskType& type : world_.application.types) {
      if (!type.period) continue;
      for (const Task& g : workspace_.query({.type = type.info.name})) {
        const TimePoint start = *g.params.get<TimePoint>(type.period->start);
        const TimePoint end = start + *g.params.get<Duration>(type.period->duration);
        if (now < start || now > end) continue;
        const auto place = world_.next_location(g);
        // At the place, with slack for a robot jostled by Avoid.
        const bool there = place && world_.is_near(*place, robot);
        auto& verdict = verdicts_[g.id];
        verdict = verdict.value_or(true) && there;
      }
    }
  }
  [[nodiscard]] bool on_time(TaskId guard) const {
    const auto it = verdicts_.find(guard);
    return it != verdicts_.end() && it->second.value_or(false);
  }

 private:
  const TaskWorkspace& workspace_;
  const WorldModel& world_;
  std::map<TaskId, std::optional<bool>> verdicts_;
};

}  // namespace

RunResult run_scenario(const ScenarioSpec& spec, const RunOptions& options) {
  const WallClock wall;  // for wall_time_s, and pacing with --realtime
  const std::uint64_t seed = options.seed.value_or(spec.seed);
  std::filesystem::create_directories(options.out);
  std::ofstream trace_file(options.out / "trace.txt");
  std::ofstream event_file(options.out / "events.jsonl");
  if (!trace_file || !event_file) throw FileError(options.out, "cannot write the run's files into this folder");

  // The world.
  RunWorld loaded{spec};
  const nav::WaypointMap& places = loaded.places;
  const app::Application& application = loaded.application;
  const WorldModel& world = loaded.model;
  // The robot: simulated here, or on the network.
  NetworkRobot* const network = options.network_robot;
  std::optional<sim::Simulator> simulator;
  if (network == nullptr) simulator.emplace(make_simulator(spec, places, seed));

  // The architecture.
  TaskTypeRegistry types;
  tasks::register_tasks(types, application);
  SourceRegistry sources;
  ManualClock clock;
  TaskWorkspace workspace{types, sources, clock};
  PerceptBuffer percepts;

  MotivationRegistry motivation_registry;
  RequestInbox inbox;  // requests as they arrive, for Obey; made before the hosts, so that it outlives them
  // The engines Plan may name: the planner module's, and one it cannot
  // make, a planner in another process.
  planner::EngineRegistry engines;
  planner::register_standard_engines(engines);
  engines.add(std::string{net::kRemoteEngine}, "a planner process on the network (mba planner serve)",
              [&](const planner::PlannerChoice&) -> std::unique_ptr<planner::Planner> {
                if (options.participant == nullptr)
                  throw std::invalid_argument(
                      "planner 'remote' (mba planner serve, on the network) is not available in this run: it was "
                      "given no DDS participant");
                return std::make_unique<net::RemotePlanner>(*options.participant, options.topic_names);
              });
  register_standard_motivations(motivation_registry, world, spec.requests, &engines, &inbox);
  BehaviorRegistry behavior_registry;
  behaviors::register_standard_behaviors(behavior_registry, places.map.grid);
  if (options.add_parts) {
    RunRegistries registries{behavior_registry, motivation_registry, engines, world};
    options.add_parts(registries);
  }
  check_architecture(spec, behavior_registry, motivation_registry);
  std::vector<std::unique_ptr<MotivationHost>> hosts;
  PlanMotivation* plan = nullptr;
  // The order they are listed in is the order they tick in when due at
  // the same instant, which keeps runs deterministic.
  for (const std::string& name : spec.architecture.motivations) {
    nlohmann::json config = settings_for(spec.motivations, name);
    if (name == "Plan") {
      for (const auto& [key, value] : spec.planner.items()) config[key] = value;
      config["enabled"] = options.planner.value_or(spec.planner_enabled);
      // A Guard is given up only when the robot's own top speed cannot reach it.
      if (!config.contains("top_speed")) config["top_speed"] = spec.max_speed;
      // Driving a robot on the network, the decision cycle must not wait
      // for the planner: its calls run on a thread of their own.
      if (options.network_robot != nullptr && !config.contains("threaded")) config["threaded"] = true;
    }
    // The abbreviation is the trace's setting, not the motivation's.
    std::string abbreviation = motivation_registry.at(name).meta.abbreviation;
    if (const auto given = config.find("abbreviation"); given != config.end()) {
      if (!given->is_string())
        fail_at_setting(spec, "motivations",
                        SettingError{name, "abbreviation", name + ": setting 'abbreviation': expected text"});
      abbreviation = given->get<std::string>();
      config.erase(given);
    }
    auto motivation = make_part(spec, "motivations", [&] { return motivation_registry.create(name, config); });
    if (name == "Plan") plan = dynamic_cast<PlanMotivation*>(motivation.get());
    const SourceId id = sources.add({name, abbreviation, motivation->kind()});
    hosts.push_back(std::make_unique<MotivationHost>(name, std::move(motivation), id, workspace, percepts));
  }

  SystemKnowHow snow;
  for (const auto& [type, behavior] : spec.architecture.snow) snow.bind(type, behavior);
  BehaviorLayer layer{workspace, snow, std::make_unique<SubsumptionArbiter>(spec.architecture.order)};
  for (const std::string& name : spec.architecture.behaviors) {
    if (name == "Localize" && !spec.localization) continue;  // the sensors' setting: the true pose instead
    const nlohmann::json config = settings_for(spec.behaviors, name);
    layer.add_behavior(name, make_part(spec, "behaviors", [&] {
                         return behavior_registry.create(name, config, {{"seed", seed}});
                       }));
  }

  // The records.
  EventLog log{workspace, event_file};
  std::optional<DecisionBroadcast> broadcast;
  if (options.participant != nullptr) broadcast.emplace(workspace, *options.participant, options.topic_names);
  layer.add_observer(log);
  TaskLedger ledger{workspace};
  PeriodWatch guards{workspace, world};
  StandstillWatch standstill{workspace, world};
  TraceRecorder trace{workspace, [&](const std::string& row) {
                        trace_file << row << '\n';
                        trace_file.flush();
                        if (options.on_row) options.on_row(row);
                      }};

  {
    nlohmann::json waypoints = nlohmann::json::object();
    for (const auto& w : places.waypoints) waypoints[w.name] = {w.position.x, w.position.y};
    waypoints[std::string{tasks::kDock}] = {places.dock.position.x, places.dock.position.y};
    log.write(mission_start(), "run",
              {{"scenario", spec.name},
               {"map", std::filesystem::absolute(places.map_file).lexically_normal().string()},
               {"waypoints", waypoints}});
  }

  // The modules, each at its rate.
  SimulatedScheduler scheduler{clock};
  MotorCommand command;
  std::optional<PoseEstimate> estimate;
  std::size_t next_switch = 0;
  int collisions = 0;
  bool robot_silent = network != nullptr;  // until it is first heard
  if (simulator) {
    scheduler.add({"simulator", kSimStep, [&](TimePoint now) {
                     simulator->command(command.linear, command.angular);
                     simulator->step();
                     if (simulator->robot().collisions() > collisions) {
                       collisions = simulator->robot().collisions();
                       const Pose2& at = simulator->true_pose();
                       log.write(now, "collision", {{"x", at.position.x}, {"y", at.position.y}, {"theta", at.theta}});
                     }
                   }});
  }
  // Wall time from the percepts' arrival to the motor command: the
  // decision layer's reaction (everything due at that instant).
  LatencyRecord reaction;
  std::optional<std::chrono::steady_clock::time_point> sensed_at;
  double lowest_battery = 1.0;
  TimePoint lowest_battery_at{};
  scheduler.add({"sensors", kSensePeriod, [&](TimePoint now) {
                   sensed_at = std::chrono::steady_clock::now();
                   std::optional<Percepts> p = simulator ? sense(*simulator, now) : network->percepts(now);
                   if (!p) return;  // nothing heard from the robot yet
                   if (p->battery < lowest_battery) {
                     lowest_battery = p->battery;
                     lowest_battery_at = now;
                   }
                   p->localization = estimate;
                   percepts.publish(std::move(*p));
                 }});
  if (options.requests != nullptr) {
    // Before the motivations: Obey, due at the same instant, takes what came.
    scheduler.add({"requests", kCyclePeriod, [&](TimePoint now) {
                     options.requests->poll(inbox);
                     if (const auto on = inbox.take_planner_switch()) {
                       if (plan) plan->set_enabled(*on);
                       log.write(now, "planner", {{"enabled", *on}});
                     }
                   }});
  }
  for (auto& host : hosts) scheduler.add(host->module());
  scheduler.add(
      {"behaviors", kCyclePeriod, [&](TimePoint now) {
         const CycleOutput out = layer.cycle(percepts.latest(), now);
         command = out.command;
         estimate = out.pose_estimate;
         // A robot that is not there gets no motion, whatever the behaviors say.
         if (network != nullptr) network->command(robot_silent ? MotorCommand{} : command);
         if (sensed_at) {
           reaction.add(
               std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - *sensed_at).count());
           sensed_at.reset();
         }
         if (broadcast) broadcast->publish_decision(now, layer);
       }});
  scheduler.add({"supervisor", seconds(1.0), [&](TimePoint now) {
                   for (; next_switch < spec.planner_switches.size() && spec.planner_switches[next_switch].at <= now;
                        ++next_switch) {
                     const bool on = spec.planner_switches[next_switch].on;
                     if (plan) plan->set_enabled(on);
                     log.write(now, "planner", {{"enabled", on}});
                   }
                   // The truth in simulation; on a robot, what it knows of itself.
                   const Pose2 pose = simulator ? simulator->true_pose() : percepts.latest().pose();
                   guards.check(now, pose.position);
                   standstill.check(now, pose.position);
                   log.write(now, "pose", {{"x", pose.position.x}, {"y", pose.position.y}, {"theta", pose.theta}});
                   if (!spec.people.empty()) {
                     auto positions = nlohmann::json::array();
                     for (const auto& person : spec.people) {
                       const Vec2 p = person.position_at(now);
                       positions.push_back({p.x, p.y});
                     }
                     log.write(now, "people", {{"positions", positions}});
                   }
                   const bool requests_made = spec.requests.empty() || now >= spec.requests.back().at;
                   if (spec.end_when_idle && !spec.requests.empty() && requests_made && ledger.all_done()) {
                     scheduler.request_stop();
                   }
                 }});
  scheduler.after_each_tick([&](TimePoint now) {
    if (plan != nullptr) {
      for (const auto& n : plan->take_notices()) {
        nlohmann::json fields = {{"summary", n.text}};
        if (!n.goal.empty()) fields["goal"] = n.goal;
        log.write(now, n.kind, fields);
      }
    }
    trace.flush(now);
    if (options.realtime) wall.sleep_until(now);
  });
  if (network == nullptr) {
    scheduler.run_until(spec.duration);
  } else {
    // The decision layer follows the robot's /clock (use_sim_time), or
    // the wall clock, and says when the robot goes silent and comes back.
    while (!scheduler.stop_requested() && clock.now() < spec.duration && !options.stop.stop_requested()) {
      network->poll();
      if (network->silent() != robot_silent) {
        robot_silent = !robot_silent;
        const std::string what = robot_silent ? "robot silent: no scan or odometry for 1 s; the motors are stopped"
                                              : "robot heard: scan and odometry";
        log.write(clock.now(), robot_silent ? "robot_silent" : "robot_heard", {{"summary", what}});
        const std::string row = fmt::format("{}  ({})", format_mm_ss(clock.now()), what);
        trace_file << row << '\n';
        if (options.on_row) options.on_row(row);
        if (robot_silent) network->command({});
      }
      const auto target = options.use_sim_time ? network->clock() : std::optional{wall.now()};
      if (target && *target > clock.now() && !robot_silent) {
        scheduler.run_until(std::min(*target, spec.duration));
      } else if (options.use_sim_time) {
        network->wait_for_clock(std::chrono::milliseconds(10));
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    }
    network->command({});
  }

  for (const auto& e : ledger.entries()) {
    if (const app::TaskType* type = application.find(e.type); type != nullptr && type->period)
      ledger.set_on_time(e.task, e.status == TaskStatus::Succeeded && guards.on_time(e.task));
  }
  const Pose2 final_pose = simulator ? simulator->true_pose() : percepts.latest().pose();
  RunResult result;
  result.summary = {
      {"scenario", spec.name},
      {"seed", seed},
      {"sim_time_s", to_seconds(clock.now())},
      {"wall_time_s", to_seconds(wall.now())},
      {"robot", simulator ? "simulated" : "network"},
      {"distance_m", simulator ? simulator->robot().distance_travelled() : network->distance()},
      {"collisions", simulator ? simulator->robot().collisions() : 0},  // a network robot's are its own
      {"battery", simulator ? simulator->battery() : percepts.latest().battery},
      {"lowest_battery", lowest_battery},
      {"lowest_battery_at_s", to_seconds(lowest_battery_at)},
      // Survive's interventions: the Recharges it asked for.
      {"recharges", workspace.query({.type = std::string{tasks::kRecharge}}).size()},
      {"final_pose", {{"x", final_pose.position.x}, {"y", final_pose.position.y}, {"theta", final_pose.theta}}},
      {"planner",
       {{"enabled", plan != nullptr && plan->enabled()},
        {"calls", plan != nullptr ? plan->calls() : 0},
        {"failures", plan != nullptr ? plan->failures() : 0},
        {"cpu_s", plan != nullptr ? plan->cpu_seconds() : 0.0},
        {"longest_call_s", plan != nullptr ? plan->longest_call_seconds() : 0.0},
        {"preempted", plan != nullptr ? plan->preemptions() : 0}}},
      {"tasks", ledger.to_json()},
      {"longest_standstill_s", to_seconds(standstill.longest())},
      {"reaction_ms",
       {{"cycles", reaction.count()},
        {"median", reaction.quantile(0.5)},
        {"p99", reaction.quantile(0.99)},
        {"max", reaction.max()}}},
      {"longest_standstill_at_s",
       standstill.longest_began() ? nlohmann::json(to_seconds(*standstill.longest_began())) : nlohmann::json(nullptr)},
  };
  std::ofstream(options.out / "summary.json") << result.summary.dump(2) << '\n';
  event_file.flush();
  viz::render_run(options.out, options.png);
  return result;
}

}  // namespace mba
