// `mba demo`: the core alone, driving a point robot in an empty room, with
// the paper's trace printed as it goes. The composition root of a run:
// registries, workspace, SNOW, behaviors, motivations, scheduler, logs.
#include <fmt/format.h>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "commands.hpp"
#include "core/behavior_layer.hpp"
#include "core/motivation_host.hpp"
#include "core/simulated_scheduler.hpp"
#include "demo_world.hpp"
#include "number_checks.hpp"
#include "trace/event_log.hpp"
#include "trace/trace_recorder.hpp"

namespace mba::cli {

namespace {

struct DemoOptions {
  double duration_s = 60.0;
  std::filesystem::path out = "runs/demo";
  bool quiet = false;
};

int run_demo(const DemoOptions& options) {
  std::filesystem::create_directories(options.out);
  std::ofstream trace_file(options.out / "trace.txt");
  std::ofstream event_file(options.out / "events.jsonl");
  if (!trace_file || !event_file) {
    fmt::print(stderr, "mba demo: cannot write into {}\n", options.out.string());
    return 2;
  }

  TaskTypeRegistry types;
  demo::register_task_types(types);
  BehaviorRegistry behaviors;
  demo::register_behaviors(behaviors);
  MotivationRegistry motivations;
  demo::register_motivations(motivations);

  ManualClock clock;
  SourceRegistry sources;
  PerceptBuffer percepts;
  TaskWorkspace workspace{types, sources, clock};

  std::vector<std::unique_ptr<MotivationHost>> hosts;
  for (const auto& entry : motivations.entries()) {
    auto motivation = motivations.create(entry.name);
    const SourceId id = sources.add({entry.name, entry.meta.abbreviation, motivation->kind()});
    hosts.push_back(std::make_unique<MotivationHost>(entry.name, std::move(motivation), id, workspace, percepts));
  }

  SystemKnowHow snow;
  for (const auto& entry : behaviors.entries()) snow.bind(entry.name, entry.name);
  BehaviorLayer layer{workspace, snow,
                      std::make_unique<SubsumptionArbiter>(std::vector<std::string>{"Avoid", "Goto", "Wander"})};
  for (const auto& entry : behaviors.entries()) layer.add_behavior(entry.name, behaviors.create(entry.name));

  EventLog log{workspace, event_file};
  layer.add_observer(log);
  TraceRecorder trace{workspace, [&](const std::string& row) {
                        trace_file << row << '\n';
                        if (!options.quiet) fmt::print("{}\n", row);
                      }};

  const demo::Room room;
  demo::PointRobot robot{{{1.0, 2.0}, 0.0}};
  MotorCommand command;
  const Duration robot_step = seconds(0.05);

  SimulatedScheduler scheduler{clock};
  scheduler.add({"robot", robot_step, [&](TimePoint now) {
                   robot.step(command, robot_step, room);
                   percepts.publish(robot.sense(room, now));
                 }});
  for (auto& host : hosts) scheduler.add(host->module());
  scheduler.add(
      {"behaviors", seconds(0.1), [&](TimePoint now) { command = layer.cycle(percepts.latest(), now).command; }});
  scheduler.after_each_tick([&](TimePoint now) { trace.flush(now); });

  if (!options.quiet) fmt::print("Time   Tasks (letter(source/parameters))\n");
  scheduler.run_until(at_seconds(options.duration_s));

  const auto open_requests = workspace.query({.type = "Goto"});
  fmt::print("\ndemo: {:.0f} s simulated, {:.1f} m driven, robot at ({:.2f}, {:.2f}); {} of {} requests still open\n",
             options.duration_s, robot.distance(), robot.pose().position.x, robot.pose().position.y,
             open_requests.size(), demo::demo_requests().size());
  fmt::print("demo: wrote {} and {}\n", (options.out / "trace.txt").string(), (options.out / "events.jsonl").string());
  return 0;
}

}  // namespace

void add_demo_command(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<DemoOptions>();
  CLI::App* demo = app.add_subcommand("demo", "Run a small demo of the MBA core: a point robot in an empty room");
  demo->add_option("--duration", options->duration_s, "Simulated seconds to run")
      ->capture_default_str()
      ->check(finite_between(0.001, kMaxMissionSeconds));
  demo->add_option("--out", options->out, "Folder for trace.txt and events.jsonl")->capture_default_str();
  demo->add_flag("--quiet", options->quiet, "Do not print the trace as it goes");
  demo->callback([options, &exit_status] { exit_status = run_demo(*options); });
}

}  // namespace mba::cli
