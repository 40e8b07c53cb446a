#include "sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mba::sim {

World::World(nav::OccupancyGrid map, std::vector<Person> people, std::vector<Door> doors)
    : map_(std::move(map)), walls_(map_), people_(std::move(people)), doors_(std::move(doors)) {}

// The exact distance from p to the nearest blocked cell (as a square),
// looking no further than `reach`; beyond it, `reach`.
double World::distance_to_walls(Vec2 p, double reach) const {
  const double res = map_.resolution();
  const Vec2 g = map_.to_grid(p);
  const int span = static_cast<int>(std::ceil(reach / res)) + 1;
  const int cx = static_cast<int>(std::floor(g.x));
  const int cy = static_cast<int>(std::floor(g.y));
  double best = reach;
  for (int y = cy - span; y <= cy + span; ++y) {
    for (int x = cx - span; x <= cx + span; ++x) {
      if (map_.is_free({x, y})) continue;
      const double dx = std::max({x - g.x, 0.0, g.x - (x + 1)});
      const double dy = std::max({y - g.y, 0.0, g.y - (y + 1)});
      best = std::min(best, std::hypot(dx, dy) * res);
    }
  }
  return best;
}

double World::clearance(Vec2 p, double radius, TimePoint t) const {
  // The distance field runs to cell centres, which is coarse for contact:
  // near a wall, measure to the cells themselves.
  const double coarse = walls_.at_world(p);
  const double near = radius + 3.0 * map_.resolution();
  double nearest = coarse > near ? coarse - map_.resolution() : distance_to_walls(p, near);
  for (const Person& person : people_) {
    nearest = std::min(nearest, distance(p, person.position_at(t)) - person.radius);
  }
  for (const Door& door : doors_) {
    if (door.closed_at(t)) nearest = std::min(nearest, distance_to_segment(p, door.a, door.b));
  }
  return nearest - radius;
}

// Amanatides and Woo's traversal: visit every cell the ray crosses, in
// order, until one is not free.
double World::cast_ray_on_map(Vec2 origin, Vec2 direction, double max_range) const {
  const Vec2 g = map_.to_grid(origin);
  // The grid may be rotated: take the direction into grid axes.
  const Vec2 gd = map_.to_grid(origin + direction) - g;
  int x = static_cast<int>(std::floor(g.x));
  int y = static_cast<int>(std::floor(g.y));
  const int step_x = gd.x > 0 ? 1 : -1;
  const int step_y = gd.y > 0 ? 1 : -1;
  constexpr double inf = std::numeric_limits<double>::infinity();
  // gd is in cells per metre of ray: these are metres of ray per cell crossed.
  const double delta_x = gd.x != 0.0 ? std::abs(1.0 / gd.x) : inf;
  const double delta_y = gd.y != 0.0 ? std::abs(1.0 / gd.y) : inf;
  double next_x = gd.x != 0.0 ? ((gd.x > 0 ? (x + 1 - g.x) : (g.x - x)) * delta_x) : inf;
  double next_y = gd.y != 0.0 ? ((gd.y > 0 ? (y + 1 - g.y) : (g.y - y)) * delta_y) : inf;
  double travelled = 0.0;  // metres
  // The hot loop of the simulator: cells read straight from the grid, the
  // bounds checked as unsigned (negative wraps to large).
  const std::int8_t* cells = map_.data().data();
  const auto w = static_cast<unsigned>(map_.width());
  const auto h = static_cast<unsigned>(map_.height());
  while (travelled <= max_range) {
    const auto ux = static_cast<unsigned>(x);
    const auto uy = static_cast<unsigned>(y);
    if (ux >= w || uy >= h) return std::min(travelled, max_range);
    const std::int8_t v = cells[static_cast<std::size_t>(uy) * w + ux];
    if (!nav::OccupancyGrid::is_free_value(v)) return std::min(travelled, max_range);
    if (next_x < next_y) {
      travelled = next_x;
      next_x += delta_x;
      x += step_x;
    } else {
      travelled = next_y;
      next_y += delta_y;
      y += step_y;
    }
  }
  return max_range;
}

namespace {

// Distance along the ray to a circle, or infinity.
double ray_circle(Vec2 origin, Vec2 direction, Vec2 centre, double radius) {
  const Vec2 oc = origin - centre;
  const double b = oc.dot(direction);
  const double c = oc.dot(oc) - radius * radius;
  const double disc = b * b - c;
  if (disc < 0.0) return std::numeric_limits<double>::infinity();
  const double root = std::sqrt(disc);
  const double t = -b - root >= 0.0 ? -b - root : -b + root;
  return t >= 0.0 ? t : std::numeric_limits<double>::infinity();
}

double ray_segment(Vec2 origin, Vec2 direction, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double denom = direction.cross(ab);
  if (std::abs(denom) < 1e-12) return std::numeric_limits<double>::infinity();
  const Vec2 ao = a - origin;
  const double t = ao.cross(ab) / denom;
  const double u = ao.cross(direction) / denom;
  return t >= 0.0 && u >= 0.0 && u <= 1.0 ? t : std::numeric_limits<double>::infinity();
}

}  // namespace

double World::cast_ray(Vec2 origin, double heading, double max_range, TimePoint t) const {
  return cast_ray(origin, Vec2{std::cos(heading), std::sin(heading)}, max_range, t);
}

double World::cast_ray(Vec2 origin, Vec2 direction, double max_range, TimePoint t) const {
  double range = cast_ray_on_map(origin, direction, max_range);
  for (const Person& person : people_) {
    range = std::min(range, ray_circle(origin, direction, person.position_at(t), person.radius));
  }
  for (const Door& door : doors_) {
    if (door.closed_at(t)) range = std::min(range, ray_segment(origin, direction, door.a, door.b));
  }
  return std::min(range, max_range);
}

}  // namespace mba::sim
