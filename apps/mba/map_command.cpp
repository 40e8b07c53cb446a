// `mba map ...`: check, path, distances and draw, over map_server maps and
// waypoint files.
#include <yaml-cpp/yaml.h>

#include <fmt/format.h>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "io/file_error.hpp"
#include "nav/distance_table.hpp"
#include "nav/map_drawing.hpp"
#include "nav/path_smoothing.hpp"
#include "nav/waypoints.hpp"

namespace mba::cli {

namespace {

struct MapOptions {
  std::string file;
  std::string from;
  std::string to;
  std::string out;
  double robot_radius = 0.3;
  bool json = false;
};

bool is_waypoints_file(const std::string& file) {
  try {
    const YAML::Node root = YAML::LoadFile(file);
    return root.IsMap() && root["waypoints"];
  } catch (const YAML::Exception&) {
    return false;  // load_map will say what is wrong with it
  }
}

void print_grid_summary(const nav::LoadedMap& map) {
  const nav::OccupancyGrid& g = map.grid;
  std::size_t free = 0;
  std::size_t occupied = 0;
  std::size_t unknown = 0;
  for (std::int8_t v : g.data()) {
    if (v < 0) {
      ++unknown;
    } else if (nav::OccupancyGrid::is_occupied_value(v)) {
      ++occupied;
    } else {
      ++free;
    }
  }
  const auto pct = [&](std::size_t n) { return 100.0 * static_cast<double>(n) / static_cast<double>(g.size()); };
  fmt::print("map: {} x {} cells of {} m ({:.2f} m x {:.2f} m), origin ({}, {}, {}), mode {}\n", g.width(), g.height(),
             g.resolution(), g.width_m(), g.height_m(), g.origin().position.x, g.origin().position.y, g.origin().theta,
             nav::to_string(map.metadata.mode));
  fmt::print("cells: {:.1f}% free, {:.1f}% occupied, {:.1f}% unknown\n", pct(free), pct(occupied), pct(unknown));
}

int check(const MapOptions& o) {
  if (!is_waypoints_file(o.file)) {
    print_grid_summary(nav::load_map(o.file));
    fmt::print("ok\n");
    return 0;
  }
  const nav::WaypointMap wm = nav::load_waypoints(o.file);
  print_grid_summary(wm.map);
  const nav::CostMap costs{wm.map.grid, {.robot_radius = o.robot_radius}};
  int problems = 0;
  for (const auto& w : wm.waypoints) {
    const auto cell = wm.map.grid.cell_of(w.position);
    const bool reachable_spot = cell && costs.traversable(*cell);
    fmt::print("waypoint {:<6} ({:7.2f}, {:6.2f})  clearance {:.2f} m{}\n", w.name, w.position.x, w.position.y,
               costs.distances().at(*cell), reachable_spot ? "" : "  (too close to a wall for the robot)");
    problems += reachable_spot ? 0 : 1;
  }
  fmt::print("dock at ({:.2f}, {:.2f}, {:.2f})\n", wm.dock.position.x, wm.dock.position.y, wm.dock.theta);
  const nav::DistanceTable table{costs, wm.waypoints};
  for (std::size_t i = 0; i < table.size(); ++i) {
    for (std::size_t j = i + 1; j < table.size(); ++j) {
      if (!table.between(i, j)) {
        fmt::print("no path from {} to {}\n", table.names()[i], table.names()[j]);
        ++problems;
      }
    }
  }
  if (problems == 0) {
    fmt::print("ok: every waypoint reachable from every other\n");
  } else {
    fmt::print("{} problem(s)\n", problems);
  }
  return problems == 0 ? 0 : 1;
}

int path(const MapOptions& o) {
  const nav::WaypointMap wm = nav::load_waypoints(o.file);
  const nav::Waypoint& from = wm.at(o.from);
  const nav::Waypoint& to = wm.at(o.to);
  const nav::CostMap costs{wm.map.grid, {.robot_radius = o.robot_radius}};
  const auto found = nav::find_path(costs, *wm.map.grid.cell_of(from.position), *wm.map.grid.cell_of(to.position),
                                    {.wall_penalty = 1.0});
  if (!found) {
    fmt::print(stderr, "mba map path: no path from {} to {} for a robot of radius {} m\n", o.from, o.to,
               o.robot_radius);
    return 1;
  }
  const auto poses = nav::smooth_path(costs, *found);
  fmt::print("{} -> {}: {:.2f} m ({} waypoints after smoothing; {:.2f} m on the grid)\n", o.from, o.to,
             nav::path_length(poses), poses.size(), found->length_m);
  return 0;
}

int distances(const MapOptions& o) {
  const nav::WaypointMap wm = nav::load_waypoints(o.file);
  const nav::CostMap costs{wm.map.grid, {.robot_radius = o.robot_radius}};
  const nav::DistanceTable table{costs, wm.waypoints};
  if (o.json) {
    nlohmann::json out = {{"waypoints", table.names()}, {"metres", nlohmann::json::array()}};
    for (std::size_t i = 0; i < table.size(); ++i) {
      nlohmann::json row = nlohmann::json::array();
      for (std::size_t j = 0; j < table.size(); ++j) {
        const auto d = table.between(i, j);
        row.push_back(d ? nlohmann::json(std::round(*d * 1000.0) / 1000.0) : nlohmann::json(nullptr));
      }
      out["metres"].push_back(row);
    }
    fmt::print("{}\n", out.dump(2));
    return 0;
  }
  fmt::print("{:>6}", "");
  for (const auto& n : table.names()) fmt::print(" {:>7}", n);
  fmt::print("\n");
  for (std::size_t i = 0; i < table.size(); ++i) {
    fmt::print("{:>6}", table.names()[i]);
    for (std::size_t j = 0; j < table.size(); ++j) {
      const auto d = table.between(i, j);
      fmt::print(" {:>7}", d ? fmt::format("{:.2f}", *d) : std::string{"-"});
    }
    fmt::print("\n");
  }
  return 0;
}

int draw(const MapOptions& o) {
  const nav::MapDescription d = nav::load_map_description(o.file);
  const std::filesystem::path out = o.out;
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  nav::MapMetadata metadata;
  metadata.image = d.image;
  metadata.resolution = d.resolution;
  nav::save_map(nav::draw_map(d), metadata, out);
  fmt::print("wrote {} and {}\n", out.string(), (out.parent_path() / d.image).string());
  return 0;
}

// Runs one map subcommand, turning bad input into a message and exit 2.
template <class F>
void run(int& exit_status, F&& command) {
  try {
    exit_status = command();
  } catch (const FileError& e) {
    fmt::print(stderr, "mba map: {}\n", e.what());
    exit_status = 2;
  } catch (const std::out_of_range& e) {
    fmt::print(stderr, "mba map: {}\n", e.what());
    exit_status = 2;
  }
}

}  // namespace

void add_map_command(CLI::App& app, int& exit_status) {
  auto o = std::make_shared<MapOptions>();
  CLI::App* map = app.add_subcommand("map", "Check maps and waypoints, plan paths, print the distance table");
  map->require_subcommand(1);
  const auto radius = [&](CLI::App* sub) {
    sub->add_option("--radius", o->robot_radius, "The robot's radius in metres, for inflation")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
  };

  CLI::App* check_cmd = map->add_subcommand("check", "Validate a map or a waypoints file and summarise it");
  check_cmd->add_option("FILE", o->file, "A map_server YAML file, or a waypoints file")->required();
  radius(check_cmd);
  check_cmd->callback([o, &exit_status] { run(exit_status, [&] { return check(*o); }); });

  CLI::App* path_cmd = map->add_subcommand("path", "Plan a path between two waypoints and print its length");
  path_cmd->add_option("WAYPOINTS", o->file, "A waypoints file")->required();
  path_cmd->add_option("--from", o->from, "Start waypoint")->required();
  path_cmd->add_option("--to", o->to, "Goal waypoint")->required();
  radius(path_cmd);
  path_cmd->callback([o, &exit_status] { run(exit_status, [&] { return path(*o); }); });

  CLI::App* table_cmd =
      map->add_subcommand("distances", "Print the shortest-path distance between every two waypoints");
  table_cmd->add_option("WAYPOINTS", o->file, "A waypoints file")->required();
  table_cmd->add_flag("--json", o->json, "Print JSON instead of a table");
  radius(table_cmd);
  table_cmd->callback([o, &exit_status] { run(exit_status, [&] { return distances(*o); }); });

  CLI::App* draw_cmd = map->add_subcommand("draw", "Draw a map from its description (walls, boxes, openings)");
  draw_cmd->add_option("DESCRIPTION", o->file, "A map description YAML file")->required();
  draw_cmd->add_option("--out", o->out, "The map YAML file to write (its image goes beside it)")->required();
  draw_cmd->callback([o, &exit_status] { run(exit_status, [&] { return draw(*o); }); });
}

}  // namespace mba::cli
