#include "nav/occupancy_grid.hpp"

#include <cmath>
#include <stdexcept>

namespace mba::nav {

OccupancyGrid::OccupancyGrid(int width, int height, double resolution, Pose2 origin, std::int8_t fill)
    : width_(width), height_(height), resolution_(resolution), origin_(origin) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("OccupancyGrid: width and height must be positive");
  if (!(resolution > 0.0)) throw std::invalid_argument("OccupancyGrid: resolution must be positive");
  cells_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill);
}

Vec2 OccupancyGrid::to_grid(Vec2 world) const {
  const Pose2 local = origin_.between({world, 0.0});
  return local.position * (1.0 / resolution_);
}

Vec2 OccupancyGrid::to_world(Vec2 grid) const { return origin_.transform(grid * resolution_); }

std::optional<Cell> OccupancyGrid::cell_of(Vec2 world) const {
  const Vec2 g = to_grid(world);
  const Cell c{static_cast<int>(std::floor(g.x)), static_cast<int>(std::floor(g.y))};
  if (!contains(c)) return std::nullopt;
  return c;
}

Vec2 OccupancyGrid::center_of(Cell c) const { return to_world({c.x + 0.5, c.y + 0.5}); }

}  // namespace mba::nav
