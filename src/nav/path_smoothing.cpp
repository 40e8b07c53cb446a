#include "nav/path_smoothing.hpp"

#include <cmath>
#include <limits>

namespace mba::nav {

bool line_of_sight(const CostMap& map, Vec2 a, Vec2 b, float max_cost) {
  // Walk the cells the segment crosses (Amanatides and Woo), in grid
  // coordinates: one conversion per end, then integer steps.
  const OccupancyGrid& grid = map.grid();
  const Vec2 ga = grid.to_grid(a);
  const Vec2 gb = grid.to_grid(b);
  Cell c{static_cast<int>(std::floor(ga.x)), static_cast<int>(std::floor(ga.y))};
  const Cell end{static_cast<int>(std::floor(gb.x)), static_cast<int>(std::floor(gb.y))};
  const Vec2 d = gb - ga;
  const int step_x = d.x > 0 ? 1 : -1;
  const int step_y = d.y > 0 ? 1 : -1;
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double delta_x = d.x != 0.0 ? std::abs(1.0 / d.x) : inf;
  const double delta_y = d.y != 0.0 ? std::abs(1.0 / d.y) : inf;
  double next_x = d.x != 0.0 ? (d.x > 0 ? c.x + 1 - ga.x : ga.x - c.x) * delta_x : inf;
  double next_y = d.y != 0.0 ? (d.y > 0 ? c.y + 1 - ga.y : ga.y - c.y) * delta_y : inf;
  const int cells = std::abs(end.x - c.x) + std::abs(end.y - c.y);
  for (int i = 0; i <= cells; ++i) {
    if (!map.traversable(c) || map.cost(c) > max_cost) return false;
    if (next_x < next_y) {
      next_x += delta_x;
      c.x += step_x;
    } else {
      next_y += delta_y;
      c.y += step_y;
    }
  }
  return true;
}

std::vector<Pose2> smooth_path(const CostMap& map, const GridPath& path, float max_cost) {
  std::vector<Vec2> points;
  if (path.cells.empty()) return {};
  std::size_t anchor = 0;
  points.push_back(map.grid().center_of(path.cells.front()));
  while (anchor + 1 < path.cells.size()) {
    // Walk on while the straight line from the anchor stays clear: linear
    // in the path's length, where trying every later cell would be quadratic.
    const Vec2 from = map.grid().center_of(path.cells[anchor]);
    std::size_t next = anchor + 1;
    while (next + 1 < path.cells.size() &&
           line_of_sight(map, from, map.grid().center_of(path.cells[next + 1]), max_cost)) {
      ++next;
    }
    points.push_back(map.grid().center_of(path.cells[next]));
    anchor = next;
  }
  std::vector<Pose2> poses;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2 d = i + 1 < points.size() ? points[i + 1] - points[i] : (i > 0 ? points[i] - points[i - 1] : Vec2{1, 0});
    poses.push_back({points[i], std::atan2(d.y, d.x)});
  }
  return poses;
}

double path_length(const std::vector<Pose2>& poses) {
  double length = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i) length += distance(poses[i - 1].position, poses[i].position);
  return length;
}

}  // namespace mba::nav
