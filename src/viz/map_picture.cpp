#include <fmt/format.h>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "viz/palette.hpp"
#include "viz/pictures.hpp"

namespace mba::viz {

namespace {

constexpr double kMargin = 24.0;
constexpr double kLegendWidth = 240.0;
constexpr double kMaxMapWidth = 1240.0;  // fits a screen with the legend

double scale_for(const nav::OccupancyGrid& map) { return std::min(30.0, kMaxMapWidth / map.width_m()); }

// Map frame (metres, y up) to picture pixels (y down).
struct Frame {
  const nav::OccupancyGrid& map;
  double scale;
  [[nodiscard]] Vec2 operator()(Vec2 world) const {
    const Vec2 g = map.to_grid(world) * map.resolution();
    return {kMargin + g.x * scale, kMargin + (map.height_m() - g.y) * scale};
  }
};

// Occupied cells as one rectangle per run of a row.
std::vector<std::pair<Vec2, Vec2>> wall_runs(const nav::OccupancyGrid& map, double scale, bool unknown) {
  std::vector<std::pair<Vec2, Vec2>> runs;
  const double cell = map.resolution() * scale;
  for (int y = 0; y < map.height(); ++y) {
    int x = 0;
    while (x < map.width()) {
      const auto matches = [&](int cx) {
        const std::int8_t v = map.at({cx, y});
        return unknown ? v < 0 : nav::OccupancyGrid::is_occupied_value(v);
      };
      if (!matches(x)) {
        ++x;
        continue;
      }
      const int start = x;
      while (x < map.width() && matches(x)) ++x;
      runs.push_back({{kMargin + start * cell, kMargin + (map.height() - 1 - y) * cell}, {(x - start) * cell, cell}});
    }
  }
  return runs;
}

void legend_item(Canvas& c, double& y, double x, const Colour& colour, const std::string& label, bool ring = false) {
  if (ring) {
    c.circle({x + 8, y - 4}, 6, {"#ffffff", 0.0}, colour, 2.0);
  } else {
    c.line({x, y - 4}, {x + 16, y - 4}, colour, 4.0);
  }
  c.text({x + 24, y}, label, 12, {"#222222", 1.0});
  y += 20;
}

const Colour kInk{"#222222", 1.0};

// A place a request names, by what it is to its task: "Guard: area",
// "Deliver-Message: from". Any application's types, by their parameters.
struct PlaceRole {
  std::string type;
  std::string param;
  [[nodiscard]] std::string label() const { return type + ": " + param; }
  friend auto operator<=>(const PlaceRole&, const PlaceRole&) = default;
};

// The roles a run's requests give its places (the tasks Obey made from
// them), each with the places, and a colour of its own: by its name, so
// that the same role has the same colour in every picture, the next free
// one when two names meet.
struct TaskPlaces {
  std::map<PlaceRole, std::set<std::string>> places;
  std::map<PlaceRole, Colour> colours;
};

TaskPlaces task_places(const RunRecord& run) {
  static constexpr std::array<const char*, 8> kColours{"#9467bd", "#ff7f0e", "#17becf", "#8c564b",
                                                       "#e377c2", "#bcbd22", "#393b79", "#637939"};
  TaskPlaces out;
  for (const auto& t : run.tasks) {
    if (t.source != "Obey") continue;
    for (const auto& [param, place] : t.places) out.places[{t.type, param}].insert(place);
  }
  std::set<std::size_t> taken;
  for (const auto& [role, where] : out.places) {
    std::size_t k = stable_hash(role.label()) % kColours.size();
    for (std::size_t tries = 0; taken.contains(k) && tries < kColours.size(); ++tries) k = (k + 1) % kColours.size();
    taken.insert(k);
    out.colours[role] = {kColours[k], 1.0};
  }
  return out;
}

// Every place a request names, ringed in its role's colour; several roles
// at one place, one ring inside the other.
void draw_task_places(const RunRecord& run, const TaskPlaces& roles, const Frame& at, double s, Canvas& c) {
  for (const auto& [name, p] : run.waypoints) {
    double radius = 0.8 * s;
    for (const auto& [role, where] : roles.places) {
      if (!where.contains(name)) continue;
      c.circle(at(p), radius, {"#ffffff", 0.0}, roles.colours.at(role), 2.5);
      radius = std::max(0.3 * s, radius - 0.15 * s);
    }
  }
}

// The robot's path, a polyline per run of the same behavior in control,
// with its start and end.
void draw_path(const RunRecord& run, const Frame& at, Canvas& c) {
  std::vector<Vec2> segment;
  std::string doing;
  const auto flush = [&] {
    if (segment.size() >= 2) c.polyline(segment, behavior_colour(doing), 2.5);
  };
  for (const auto& sample : run.path) {
    if (!segment.empty() && sample.doing != doing) {
      segment.push_back(at(sample.pose.position));  // joined to the next colour
      flush();
      segment = {segment.back()};
    }
    doing = sample.doing;
    segment.push_back(at(sample.pose.position));
  }
  flush();
  if (!run.path.empty()) {
    c.circle(at(run.path.front().pose.position), 6, {"#ffffff", 1.0}, kInk, 2.0);
    c.circle(at(run.path.back().pose.position), 6, kInk, kInk, 2.0);
  }
}

// The collisions as crosses, then every waypoint with its name.
void draw_marks(const RunRecord& run, const Frame& at, Canvas& c) {
  for (Vec2 p : run.collisions) {
    const Vec2 q = at(p);
    c.line(q + Vec2{-7, -7}, q + Vec2{7, 7}, {"#d62728", 1.0}, 3.0);
    c.line(q + Vec2{-7, 7}, q + Vec2{7, -7}, {"#d62728", 1.0}, 3.0);
  }
  for (const auto& [name, p] : run.waypoints) {
    const Vec2 q = at(p);
    if (name == "dock") {
      c.rect(q - Vec2{6, 6}, {12, 12}, {"#2ca02c", 1.0});
    } else {
      c.circle(q, 4, kInk, kInk, 1.0);
    }
    c.text(q + Vec2{8, -8}, name, 13, kInk, Anchor::Start, true);
  }
}

// The legend, right of the map at `x`.
void draw_legend(const RunRecord& run, const TaskPlaces& roles, double x, Canvas& c) {
  double y = kMargin + 12;
  c.text({x, y}, "Path: behavior in control", 13, kInk, Anchor::Start, true);
  y += 22;
  std::set<std::string> behaviors;
  for (const auto& sample : run.path) behaviors.insert(sample.doing);
  for (const auto& b : behaviors) legend_item(c, y, x, behavior_colour(b), b.empty() ? "none (stopped)" : b);
  y += 10;
  c.text({x, y}, "Places the requests name", 13, kInk, Anchor::Start, true);
  y += 22;
  for (const auto& [role, colour] : roles.colours) legend_item(c, y, x, colour, role.label(), true);
  c.rect({x + 2, y - 10}, {12, 12}, {"#2ca02c", 1.0});
  c.text({x + 24, y}, "dock", 12, kInk);
  y += 20;
  if (!run.people.empty()) legend_item(c, y, x, {"#888888", 0.5}, "people's paths");
  if (!run.collisions.empty())
    legend_item(c, y, x, {"#d62728", 1.0}, fmt::format("collision ({})", run.collisions.size()));
  c.circle({x + 8, y - 4}, 5, {"#ffffff", 1.0}, kInk, 2.0);
  c.text({x + 24, y}, "start", 12, kInk);
  y += 20;
  c.circle({x + 8, y - 4}, 5, kInk, kInk, 2.0);
  c.text({x + 24, y}, "end", 12, kInk);
}

}  // namespace

Size map_picture_size(const nav::OccupancyGrid& map) {
  const double s = scale_for(map);
  return {2 * kMargin + map.width_m() * s + kLegendWidth, 2 * kMargin + map.height_m() * s + 24};
}

void draw_map_picture(const RunRecord& run, const nav::OccupancyGrid& map, Canvas& c) {
  const double s = scale_for(map);
  const Frame at{map, s};
  c.text({kMargin, 16}, fmt::format("{} — the robot's path", run.scenario), 14, kInk, Anchor::Start, true);
  c.rects(wall_runs(map, s, true), {"#dddddd", 1.0});
  c.rects(wall_runs(map, s, false), {"#333333", 1.0});
  // People, under the robot.
  for (const auto& track : run.people) {
    std::vector<Vec2> points;
    for (Vec2 p : track) points.push_back(at(p));
    c.polyline(points, {"#888888", 0.5}, 1.5);
  }
  const TaskPlaces roles = task_places(run);
  draw_task_places(run, roles, at, s, c);
  draw_path(run, at, c);
  draw_marks(run, at, c);
  draw_legend(run, roles, 2 * kMargin + map.width_m() * s, c);
  const Size size = map_picture_size(map);
  c.text({kMargin, size.height - 8},
         fmt::format("{:.0f} m by {:.0f} m; grid {} m", map.width_m(), map.height_m(), map.resolution()), 11,
         {"#666666", 1.0});
}

}  // namespace mba::viz
