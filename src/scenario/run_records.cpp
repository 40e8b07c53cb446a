#include "scenario/run_records.hpp"

#include <filesystem>

#include "io/file_error.hpp"
#include "motivations/framework_tasks.hpp"
#include "net/participant_on_demand.hpp"

namespace mba {

namespace {

std::ofstream open_in(const std::filesystem::path& folder, const char* name) {
  std::filesystem::create_directories(folder);
  std::ofstream file(folder / name);
  if (!file) throw FileError(folder, "cannot write the run's files into this folder");
  return file;
}

}  // namespace

RunRecords::RunRecords(const ScenarioSpec& spec, const RunWorld& world, RunArchitecture& architecture,
                       const RunOptions& options)
    : run_options(options),
      trace_file(open_in(options.out, "trace.txt")),
      event_file(open_in(options.out, "events.jsonl")),
      log{architecture.workspace(), event_file},
      ledger{architecture.workspace(), world.application},
      guards{architecture.workspace(), world.model},
      standstill{architecture.workspace(), world.model},
      trace{architecture.workspace(), [this](const std::string& row) { note(row); }} {
  if (const net::Participant* participant = options.participant ? options.participant->made() : nullptr)
    broadcast.emplace(architecture.workspace(), *participant, options.topic_names);
  architecture.layer().add_observer(log);
  nlohmann::json waypoints = nlohmann::json::object();
  for (const auto& w : world.places.waypoints) waypoints[w.name] = {w.position.x, w.position.y};
  waypoints[std::string{tasks::kDock}] = {world.places.dock.position.x, world.places.dock.position.y};
  log.write(mission_start(), "run",
            {{"scenario", spec.name},
             {"map", std::filesystem::absolute(world.places.map_file).lexically_normal().string()},
             {"waypoints", waypoints}});
}

void RunRecords::note(const std::string& row) {
  trace_file << row << '\n';
  trace_file.flush();  // a trace a user watches with tail -f
  if (run_options.on_row) run_options.on_row(row);
}

}  // namespace mba
