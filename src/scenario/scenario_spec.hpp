#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "application/application.hpp"
#include "motivations/requests.hpp"
#include "nav/waypoints.hpp"
#include "scenario/architecture_spec.hpp"
#include "sim/door.hpp"
#include "sim/people.hpp"

namespace mba {

struct PlannerSwitch {
  TimePoint at;
  bool on = false;
};

// A scenario as its file describes it (docs/SCENARIOS.md).
struct ScenarioSpec {
  std::filesystem::path file;
  std::string name;
  std::filesystem::path application;  // resolved against the scenario's folder; empty: the paper's, built in
  std::filesystem::path waypoints;    // resolved against the scenario's folder
  // The two files as the reader loaded them to check the scenario, so that
  // a run loads each once; none (a spec made in code): the run loads them.
  std::shared_ptr<const nav::WaypointMap> loaded_waypoints;
  std::shared_ptr<const app::Application> loaded_application;
  std::uint64_t seed = 1;
  TimePoint duration = at_seconds(30 * 60);
  bool end_when_idle = true;

  std::string start = "p1";  // a waypoint, or the dock
  double start_yaw = 0.0;
  double max_speed = 0.5;
  double battery = 1.0;       // state of charge at the start
  double battery_wh = 100.0;  // capacity
  double standing_w = 5.0;    // the electronics, always
  double driving_w = 20.0;    // more, at full speed
  double charging_w = 60.0;   // into the battery, standing at the dock

  std::vector<UserRequest> requests;
  std::vector<PlannerSwitch> planner_switches;
  std::vector<sim::Person> people;
  std::vector<sim::Door> doors;

  bool localization = true;
  double laser_noise = 0.01;     // m
  double laser_dropout = 0.0;    // probability
  double odometry_noise = 0.02;  // relative

  // The parts and their wiring: the paper's, with what the application's
  // `architecture:` and then the scenario's say laid over it.
  ArchitectureSpec architecture = paper_architecture();
  // Settings by behavior name and by motivation name (and `abbreviation`),
  // passed to the plug-ins; the file's `planner:` section is Plan's.
  nlohmann::json behaviors = nlohmann::json::object();
  nlohmann::json motivations = nlohmann::json::object();

  // Where the file gives each part and setting of `behaviors`,
  // `motivations` and `planner` ("motivations.Survive", "planner.speed",
  // "behaviors.Goto.max_speed"): a setting a part refuses when the run
  // starts is reported at its line.
  // The architecture's lists may come from the application's file: a
  // place names its file (empty: this scenario's).
  using Place = app::FilePlace;
  std::map<std::string, Place, std::less<>> setting_places;
};

// The motivation the file's `planner:` section and `mba run --planner`
// address: the standard Plan (docs/SCENARIOS.md).
inline constexpr std::string_view kPlannerPart = "Plan";

// The Plan motivation's settings, the `planner:` section's among them.
[[nodiscard]] const nlohmann::json& planner_settings(const ScenarioSpec& spec);
[[nodiscard]] nlohmann::json& planner_settings(ScenarioSpec& spec);
// Plan on or off at the start, as `planner: {enabled}` says it: `mba run
// --planner`, the suite's two runs of a scenario.
void set_planner(ScenarioSpec& spec, bool on);

}  // namespace mba
