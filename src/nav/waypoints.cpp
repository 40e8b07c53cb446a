#include "nav/waypoints.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "io/plain_name.hpp"
#include "io/yaml_file.hpp"

namespace mba::nav {

const Waypoint* WaypointMap::find(std::string_view name) const {
  for (const auto& w : waypoints) {
    if (w.name == name) return &w;
  }
  return nullptr;
}

Waypoint WaypointMap::dock_place() const {
  const Waypoint* named = find(kDockName);
  return {std::string{kDockName}, dock.position, std::nullopt, named != nullptr ? named->radius : 0.5};
}

const Waypoint& WaypointMap::at(std::string_view name) const {
  if (const Waypoint* w = find(name)) return *w;
  std::string known;
  for (const auto& w : waypoints) known += (known.empty() ? "" : ", ") + w.name;
  throw std::out_of_range(fmt::format("unknown waypoint '{}' (known: {})", name, known));
}

namespace {

constexpr double kMaxWaypointRadius = 10.0;

// A waypoint is an object of the planning problem and a word of the trace:
// a letter, then letters, digits, '-' and '_' (PDDL's names).
bool waypoint_name(const std::string& name) { return is_plain_name(name, {.longest = 64, .letter_first = true}); }

Waypoint parse_waypoint(const YamlFile& file, const std::string& name, const YAML::Node& node) {
  Waypoint w{name, {}, std::nullopt, 0.5};
  const std::string expected = "[x, y] or {x, y, yaw, radius} in metres";
  if (node.IsSequence()) {
    if (node.size() != 2) file.fail(node, fmt::format("waypoint '{}': expected {}", name, expected));
    w.position = {file.as<double>(node[0], name + " x", "a number"), file.as<double>(node[1], name + " y", "a number")};
  } else if (node.IsMap()) {
    file.reject_unknown_keys(node, {"x", "y", "yaw", "radius"}, fmt::format("waypoint '{}'", name));
    w.position = {file.get<double>(node, "x", "a number"), file.get<double>(node, "y", "a number")};
    if (node["yaw"]) w.yaw = file.as<double>(node["yaw"], "yaw", "a number of radians");
    w.radius = file.get_or<double>(node, "radius", 0.5, "a positive number of metres");
    // How near counts as there: beyond a room's size it would mean anywhere.
    if (!(w.radius > 0.0 && w.radius <= kMaxWaypointRadius))
      file.fail(node["radius"], fmt::format("radius: expected a positive number of metres up to {:g}, got {}",
                                            kMaxWaypointRadius, node["radius"].Scalar()));
  } else {
    file.fail(node, fmt::format("waypoint '{}': expected {}", name, expected));
  }
  return w;
}

void check_in_free_space(const YamlFile& file, const YAML::Node& node, const OccupancyGrid& grid, Vec2 p,
                         const std::string& what) {
  const auto cell = grid.cell_of(p);
  if (!cell) {
    file.fail(node, fmt::format("{} at ({}, {}) is off the map (which spans x {} to {}, y {} to {})", what, p.x, p.y,
                                grid.origin().position.x, grid.origin().position.x + grid.width_m(),
                                grid.origin().position.y, grid.origin().position.y + grid.height_m()));
  }
  if (!grid.is_free(*cell)) {
    file.fail(node, fmt::format("{} at ({}, {}) is in a wall or in unknown space", what, p.x, p.y));
  }
}

}  // namespace

WaypointMap load_waypoints(const std::filesystem::path& path) {
  const YamlFile file{path};
  const YAML::Node& root = file.root();
  file.require_map(root, "waypoints file");
  file.reject_unknown_keys(root, {"map", "waypoints", "dock"}, "waypoints file");
  WaypointMap result;
  result.map_file = file.resolve(file.get<std::string>(root, "map", "the map's YAML file, relative to this file"));
  try {
    result.map = load_map(result.map_file);
  } catch (const FileError& e) {
    file.fail(root["map"], fmt::format("map: {}", e.what()));
  }
  const OccupancyGrid& grid = result.map.grid;

  const YAML::Node list = root["waypoints"];
  if (!list) file.fail(root, "missing field 'waypoints' (a mapping from name to [x, y])");
  if (!list.IsMap() || list.size() == 0) file.fail(list, "waypoints: expected a mapping from name to [x, y]");
  for (const auto& entry : list) {
    const std::string name = entry.first.Scalar();
    if (result.find(name) != nullptr) file.fail(entry.first, fmt::format("waypoint '{}' is defined twice", name));
    if (!waypoint_name(name))
      file.fail(entry.first, fmt::format("waypoint '{}': a name is a letter, then letters, digits, '-' and '_' "
                                         "(at most 64): it is an object of the planning problem",
                                         name));
    Waypoint w = parse_waypoint(file, name, entry.second);
    check_in_free_space(file, entry.second, grid, w.position, fmt::format("waypoint '{}'", name));
    result.waypoints.push_back(std::move(w));
  }

  const YAML::Node dock = root["dock"];
  if (!dock) file.fail(root, "missing field 'dock' ([x, y, yaw] of the charging station)");
  if (!dock.IsSequence() || dock.size() != 3) file.fail(dock, "dock: expected [x, y, yaw] of the charging station");
  result.dock = {{file.as<double>(dock[0], "dock x", "a number"), file.as<double>(dock[1], "dock y", "a number")},
                 file.as<double>(dock[2], "dock yaw", "a number of radians")};
  check_in_free_space(file, dock, grid, result.dock.position, "the dock");
  return result;
}

}  // namespace mba::nav
