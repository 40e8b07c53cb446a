#include "scenario/scenario_runner.hpp"

#include <fmt/format.h>

#include <fstream>
#include <optional>
#include <thread>

#include "bridge/network_robot.hpp"
#include "bridge/request_bridge.hpp"
#include "core/simulated_scheduler.hpp"
#include "motivations/framework_tasks.hpp"
#include "scenario/latency_record.hpp"
#include "scenario/run_architecture.hpp"
#include "scenario/run_records.hpp"
#include "scenario/run_world.hpp"
#include "scenario/scenario_simulator.hpp"
#include "viz/render.hpp"

namespace mba {

namespace {

constexpr Duration kCyclePeriod = std::chrono::milliseconds(100);

// A run under way: its parts, the robot (simulated or on the network), and
// what the scheduled modules share from tick to tick.
struct Run {
  const ScenarioSpec& spec;
  const RunOptions& options;
  const std::uint64_t seed;
  const WallClock wall;  // for wall_time_s, and pacing with --realtime
  RunWorld world{spec};
  NetworkRobot* const network = options.network_robot;
  std::optional<sim::Simulator> simulator;
  RunArchitecture architecture{spec, world, options, seed};
  RunRecords records{spec, world, architecture, options};
  SimulatedScheduler scheduler{architecture.clock()};

  MotorCommand command;
  std::optional<PoseEstimate> estimate;
  std::size_t next_switch = 0;
  int collisions = 0;
  bool robot_silent = network != nullptr;  // until it is first heard
  bool stopped = false;                    // by options.stop, before the end
  // Wall time from the percepts' arrival to the motor command: the
  // decision layer's reaction (everything due at that instant).
  LatencyRecord reaction;
  std::optional<std::chrono::steady_clock::time_point> sensed_at;
  double lowest_battery = 1.0;
  TimePoint lowest_battery_at{};

  Run(const ScenarioSpec& s, const RunOptions& o)
      : spec(s), options(o), seed(o.seed.value_or(s.seed)), simulator(make_robot(s, o, world, seed)) {}

  // The robot: simulated here, unless it is on the network. Made before
  // the architecture, as it always was.
  static std::optional<sim::Simulator> make_robot(const ScenarioSpec& s, const RunOptions& o, const RunWorld& w,
                                                  std::uint64_t seed) {
    if (o.network_robot != nullptr) return std::nullopt;
    return make_simulator(s, w.places, seed);
  }
  [[nodiscard]] Pose2 pose() { return simulator ? simulator->true_pose() : architecture.percepts().latest().pose(); }
};

void schedule_robot(Run& run) {
  if (run.simulator) {
    run.scheduler.add(
        {"simulator", kSimStep, [&run](TimePoint now) {
           sim::Simulator& simulator = *run.simulator;
           simulator.command(run.command.linear, run.command.angular);
           simulator.step();
           if (simulator.robot().collisions() > run.collisions) {
             run.collisions = simulator.robot().collisions();
             const Pose2& at = simulator.true_pose();
             run.records.log.write(now, "collision", {{"x", at.position.x}, {"y", at.position.y}, {"theta", at.theta}});
           }
         }});
  }
  run.scheduler.add({"sensors", kSensePeriod, [&run](TimePoint now) {
                       run.sensed_at = std::chrono::steady_clock::now();
                       std::optional<Percepts> p =
                           run.simulator ? sense(*run.simulator, now) : run.network->percepts(now);
                       if (!p) return;  // nothing heard from the robot yet
                       if (p->battery < run.lowest_battery) {
                         run.lowest_battery = p->battery;
                         run.lowest_battery_at = now;
                       }
                       p->localization = run.estimate;
                       run.architecture.percepts().publish(std::move(*p));
                     }});
}

void switch_planner(Run& run, TimePoint now, bool on) {
  if (PlanMotivation* plan = run.architecture.plan()) plan->set_enabled(on);
  run.records.log.write(now, "planner", {{"enabled", on}});
}

void schedule_decisions(Run& run) {
  if (run.options.requests != nullptr) {
    // Before the motivations: Obey, due at the same instant, takes what came.
    run.scheduler.add({"requests", kCyclePeriod, [&run](TimePoint now) {
                         run.options.requests->poll(run.architecture.inbox());
                         if (const auto on = run.architecture.inbox().take_planner_switch())
                           switch_planner(run, now, *on);
                       }});
  }
  for (auto& host : run.architecture.hosts()) run.scheduler.add(host->module());
  run.scheduler.add(
      {"behaviors", kCyclePeriod, [&run](TimePoint now) {
         BehaviorLayer& layer = run.architecture.layer();
         const CycleOutput out = layer.cycle(run.architecture.percepts().latest(), now);
         run.command = out.command;
         run.estimate = out.pose_estimate;
         // A robot that is not there gets no motion, whatever the behaviors say.
         if (run.network != nullptr) run.network->command(run.robot_silent ? MotorCommand{} : run.command);
         if (run.sensed_at) {
           run.reaction.add(
               std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - *run.sensed_at).count());
           run.sensed_at.reset();
         }
         if (run.records.broadcast) run.records.broadcast->publish_decision(now, layer);
       }});
}

void schedule_supervisor(Run& run) {
  run.scheduler.add(
      {"supervisor", seconds(1.0), [&run](TimePoint now) {
         const ScenarioSpec& spec = run.spec;
         for (; run.next_switch < spec.planner_switches.size() && spec.planner_switches[run.next_switch].at <= now;
              ++run.next_switch)
           switch_planner(run, now, spec.planner_switches[run.next_switch].on);
         // The truth in simulation; on a robot, what it knows of itself.
         const Pose2 pose = run.pose();
         run.records.guards.check(now, pose.position);
         run.records.standstill.check(now, pose.position);
         run.records.log.write(now, "pose", {{"x", pose.position.x}, {"y", pose.position.y}, {"theta", pose.theta}});
         if (!spec.people.empty()) {
           auto positions = nlohmann::json::array();
           for (const auto& person : spec.people) {
             const Vec2 p = person.position_at(now);
             positions.push_back({p.x, p.y});
           }
           run.records.log.write(now, "people", {{"positions", positions}});
         }
         const bool requests_made = spec.requests.empty() || now >= spec.requests.back().at;
         if (spec.end_when_idle && !spec.requests.empty() && requests_made && run.records.ledger.all_done())
           run.scheduler.request_stop();
       }});
  run.scheduler.after_each_tick([&run](TimePoint now) {
    if (PlanMotivation* plan = run.architecture.plan()) {
      for (const auto& n : plan->take_notices()) {
        nlohmann::json fields = {{"summary", n.text}};
        if (!n.goal.empty()) fields["goal"] = n.goal;
        run.records.log.write(now, n.kind, fields);
      }
    }
    run.records.trace.flush(now);
    if (run.options.stop.stop_requested()) {
      run.stopped = true;
      run.scheduler.request_stop();
    }
    if (run.options.realtime) run.wall.sleep_until(now);
  });
}

// The decision layer follows the robot's /clock (use_sim_time), or the wall
// clock, and says when the robot goes silent and comes back.
void drive_network_robot(Run& run) {
  NetworkRobot& network = *run.network;
  const ManualClock& clock = run.architecture.clock();
  const TimePoint end = run.spec.duration;
  while (!run.scheduler.stop_requested() && clock.now() < end && !run.options.stop.stop_requested()) {
    network.poll();
    if (network.silent() != run.robot_silent) {
      run.robot_silent = !run.robot_silent;
      const std::string what = run.robot_silent ? "robot silent: no scan or odometry for 1 s; the motors are stopped"
                                                : "robot heard: scan and odometry";
      run.records.log.write(clock.now(), run.robot_silent ? "robot_silent" : "robot_heard", {{"summary", what}});
      run.records.note(fmt::format("{}  ({})", format_mm_ss(clock.now()), what));
      if (run.robot_silent) network.command({});
    }
    const auto target = run.options.use_sim_time ? network.clock() : std::optional{run.wall.now()};
    if (target && *target > clock.now() && !run.robot_silent) {
      run.scheduler.run_until(std::min(*target, end));
    } else if (run.options.use_sim_time) {
      network.wait_for_clock(std::chrono::milliseconds(10));
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  if (run.options.stop.stop_requested()) run.stopped = true;
  network.command({});
}

nlohmann::json planner_summary(const PlanMotivation* plan) {
  return {{"enabled", plan != nullptr && plan->enabled()},
          {"calls", plan != nullptr ? plan->calls() : 0},
          {"failures", plan != nullptr ? plan->failures() : 0},
          {"cpu_s", plan != nullptr ? plan->cpu_seconds() : 0.0},
          {"longest_call_s", plan != nullptr ? plan->longest_call_seconds() : 0.0},
          {"preempted", plan != nullptr ? plan->preemptions() : 0}};
}

nlohmann::json summary_of(Run& run) {
  RunRecords& records = run.records;
  for (const auto& e : records.ledger.entries()) {
    if (const app::TaskType* type = run.world.application.find(e.type); type != nullptr && type->period)
      records.ledger.set_on_time(e.task, e.status == TaskStatus::Succeeded && records.guards.on_time(e.task));
  }
  const sim::Simulator* simulator = run.simulator ? &*run.simulator : nullptr;
  const Pose2 final_pose = run.pose();
  const StandstillWatch& standstill = records.standstill;
  return {
      {"scenario", run.spec.name},
      {"seed", run.seed},
      {"sim_time_s", to_seconds(run.architecture.clock().now())},
      {"stopped", run.stopped},
      {"wall_time_s", to_seconds(run.wall.now())},
      {"robot", simulator != nullptr ? "simulated" : "network"},
      {"distance_m", simulator != nullptr ? simulator->robot().distance_travelled() : run.network->distance()},
      {"collisions", simulator != nullptr ? simulator->robot().collisions() : 0},  // a network robot's are its own
      {"battery", simulator != nullptr ? simulator->battery() : run.architecture.percepts().latest().battery},
      {"lowest_battery", run.lowest_battery},
      {"lowest_battery_at_s", to_seconds(run.lowest_battery_at)},
      // Survive's interventions: the Recharges it asked for.
      {"recharges", run.architecture.workspace().query({.type = std::string{tasks::kRecharge}}).size()},
      {"final_pose", {{"x", final_pose.position.x}, {"y", final_pose.position.y}, {"theta", final_pose.theta}}},
      {"planner", planner_summary(run.architecture.plan())},
      {"tasks", records.ledger.to_json()},
      {"longest_standstill_s", to_seconds(standstill.longest())},
      {"reaction_ms",
       {{"cycles", run.reaction.count()},
        {"median", run.reaction.quantile(0.5)},
        {"p99", run.reaction.quantile(0.99)},
        {"max", run.reaction.max()}}},
      {"longest_standstill_at_s",
       standstill.longest_began() ? nlohmann::json(to_seconds(*standstill.longest_began())) : nlohmann::json(nullptr)},
  };
}

}  // namespace

// The stages of a run, each its own: the world loaded, the robot made, the
// decision layer built from the scenario's architecture, the records
// attached (all in Run's members, in that order); then the modules
// scheduled, the run driven, and the summary written.
RunResult run_scenario(const ScenarioSpec& spec, const RunOptions& options) {
  Run run{spec, options};
  schedule_robot(run);
  schedule_decisions(run);
  schedule_supervisor(run);
  if (run.network == nullptr) {
    run.scheduler.run_until(spec.duration);
  } else {
    drive_network_robot(run);
  }
  RunResult result;
  result.summary = summary_of(run);
  std::ofstream(options.out / "summary.json") << result.summary.dump(2) << '\n';
  run.records.event_file.flush();
  viz::render_run(options.out, options.png, run.world.places.map.grid);
  return result;
}

}  // namespace mba
