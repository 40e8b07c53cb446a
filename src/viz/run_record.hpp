#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "geometry/pose.hpp"

namespace mba::viz {

struct Interval {
  double from = 0.0;  // seconds
  double to = 0.0;
};

// A task as the pictures show it: when it was in the workspace, selected,
// carried out by a behavior, and in control of the robot.
struct TaskLane {
  std::uint64_t id = 0;
  std::string type;
  std::string source;
  std::string label;  // as the trace writes it, when known: "D(O/p3,p8)"
  std::uint64_t parent = 0;
  bool in_trace = true;  // false for types the trace leaves out (Goto legs)
  Interval present;
  std::vector<Interval> selected;
  std::vector<Interval> activated;
  std::vector<Interval> exploited;
  std::map<std::string, std::string> places;  // parameter name -> waypoint
};

struct PoseSample {
  double t = 0.0;
  Pose2 pose;
  std::string doing;  // the exploited behavior then, "" when none
};

struct Mark {
  double t = 0.0;
  std::string text;
};

// A run, read back from its events.jsonl: everything the pictures draw.
struct RunRecord {
  std::string scenario;
  std::filesystem::path map_file;
  std::map<std::string, Vec2> waypoints;  // and "dock"
  double end = 0.0;                       // seconds
  std::vector<TaskLane> tasks;            // in id order
  std::vector<PoseSample> path;
  std::vector<std::vector<Vec2>> people;  // one track per person
  std::vector<Vec2> collisions;
  std::vector<Mark> planner;  // switches, calls and plans
};

// Throws FileError on a file that is not an MBA event log.
[[nodiscard]] RunRecord read_run(const std::filesystem::path& events_jsonl);

}  // namespace mba::viz
