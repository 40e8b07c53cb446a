#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "nav/map_io.hpp"

namespace mba::nav {

struct Waypoint {
  std::string name;
  Vec2 position;
  std::optional<double> yaw;  // a heading to arrive with, if it matters
  double radius = 0.5;        // how close counts as "there", in metres
};

// The named places of a map, from a waypoints YAML file:
//
//   map: office.yaml            # relative to this file
//   waypoints:
//     p1: [2.0, 3.5]
//     p2: {x: 10.0, y: 3.5, yaw: 1.57, radius: 0.8}
//   dock: [1.0, 1.0, 0.0]       # the charging station
// The dock's name as a place: in requests, and in problems that plan with it.
inline constexpr std::string_view kDockName = "dock";

struct WaypointMap {
  std::filesystem::path map_file;
  LoadedMap map;
  std::vector<Waypoint> waypoints;  // in file order
  Pose2 dock;

  [[nodiscard]] const Waypoint* find(std::string_view name) const;
  // The dock as a place: at the dock's position, with the radius of a
  // waypoint named dock if the file has one, else 0.5 m.
  [[nodiscard]] Waypoint dock_place() const;
  // Throws std::out_of_range naming the known waypoints.
  [[nodiscard]] const Waypoint& at(std::string_view name) const;
};

// Reads the waypoints and the map they name. A waypoint or dock in a wall or
// off the map is refused with its line.
[[nodiscard]] WaypointMap load_waypoints(const std::filesystem::path& file);

}  // namespace mba::nav
