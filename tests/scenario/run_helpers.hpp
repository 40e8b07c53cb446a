#pragma once

// Helpers of the end-to-end tests: run a shipped scenario into a temporary
// folder and read back what it wrote.
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "io/file_error.hpp"
#include "scenario/scenario_file.hpp"
#include "scenario/scenario_runner.hpp"
#include "temp_dir.hpp"

namespace mba {

inline const std::filesystem::path kScenarios = MBA_SOURCE_DIR "/scenarios";

inline std::string read(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

inline std::vector<nlohmann::json> events_of(const std::filesystem::path& dir) {
  std::vector<nlohmann::json> events;
  std::istringstream in(read(dir / "events.jsonl"));
  for (std::string line; std::getline(in, line);) events.push_back(nlohmann::json::parse(line));
  return events;
}

// A run's files, in a folder of its own that goes with it.
struct RunFiles {
  test::TempDir folder;
  std::filesystem::path dir = folder.path();
  nlohmann::json summary;
  std::vector<std::string> trace;
};

inline RunFiles run(const std::string& scenario, const std::string& tag = "", std::optional<bool> planner = {}) {
  RunFiles r{test::TempDir{"mba-run-" + std::filesystem::path(scenario).stem().string() + tag}};
  RunOptions options;
  options.out = r.dir;
  options.on_row = [&](const std::string& row) { r.trace.push_back(row); };
  ScenarioSpec spec = load_scenario(kScenarios / scenario);
  if (planner) set_planner(spec, *planner);
  r.summary = run_scenario(spec, options).summary;
  return r;
}

// A shipped scenario with its planner settings changed (an engine, a command).
inline RunFiles run_with_planner(const std::string& scenario, const std::string& tag, const nlohmann::json& planner) {
  RunFiles r{test::TempDir{"mba-run-" + tag}};
  ScenarioSpec spec = load_scenario(kScenarios / scenario);
  for (const auto& [key, value] : planner.items()) planner_settings(spec)[key] = value;
  RunOptions options;
  options.out = r.dir;
  options.on_row = [&](const std::string& row) { r.trace.push_back(row); };
  r.summary = run_scenario(spec, options).summary;
  return r;
}

// A scenario of a test's own: `text` written to `folder`/scenario.yaml and
// run into `folder`/run with `options`; its summary.
inline nlohmann::json run_text(const std::filesystem::path& folder, const std::string& text, RunOptions options = {}) {
  const auto file = folder / "scenario.yaml";
  std::ofstream(file) << text;
  options.out = folder / "run";
  return run_scenario(load_scenario(file), options).summary;
}

// What `make()` refuses, as its FileError says it; "no error" when it runs.
template <class Make>
std::string file_error_of(Make make) {
  try {
    (void)make();
  } catch (const FileError& e) {
    return e.what();
  }
  return "no error";
}

inline const nlohmann::json& task(const RunFiles& r, const std::string& id) {
  for (const auto& t : r.summary["tasks"]) {
    if (t["id"] == id) return t;
  }
  throw std::runtime_error("no task " + id);
}

// The areas where the robot stayed (Rest tasks), in order: the visits.
inline std::vector<std::string> stays(const RunFiles& r) {
  std::vector<std::string> areas;
  for (const auto& e : events_of(r.dir)) {
    if (e["event"] == "task_added" && e["type"] == "Rest") areas.push_back(e["params"]["area"]["waypoint"]);
  }
  return areas;
}

// The events of one kind, in order.
inline std::vector<nlohmann::json> events_named(const RunFiles& r, const std::string& name) {
  std::vector<nlohmann::json> out;
  for (auto& e : events_of(r.dir))
    if (e["event"] == name) out.push_back(std::move(e));
  return out;
}

// When a Deliver-Message got its message (its stage turned to give); -1 if never.
inline double message_got_at(const RunFiles& r, const std::string& request) {
  for (const auto& e : events_named(r, "task_modified"))
    if (e["params"].value("request", std::string{}) == request && e["params"].value("stage", std::string{}) == "give")
      return e["t"].get<double>();
  return -1.0;
}

}  // namespace mba
