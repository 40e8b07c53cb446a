#include "nav/occupancy_grid.hpp"

#include <cmath>
#include <stdexcept>

namespace mba::nav {

OccupancyGrid::OccupancyGrid(int width, int height, double resolution, Pose2 origin, std::int8_t fill)
    : width_(width),
      height_(height),
      resolution_(resolution),
      origin_(origin),
      cos_yaw_(std::cos(origin.theta)),
      sin_yaw_(std::sin(origin.theta)) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("OccupancyGrid: width and height must be positive");
  if (!(resolution > 0.0)) throw std::invalid_argument("OccupancyGrid: resolution must be positive");
  cells_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill);
}

std::optional<Cell> OccupancyGrid::cell_of(Vec2 world) const {
  const Vec2 g = to_grid(world);
  // In doubles first: a point far off the map (or NaN) does not fit an int.
  if (!(g.x >= 0.0 && g.y >= 0.0 && g.x < width_ && g.y < height_)) return std::nullopt;
  return Cell{static_cast<int>(g.x), static_cast<int>(g.y)};
}

Vec2 OccupancyGrid::center_of(Cell c) const { return to_world({c.x + 0.5, c.y + 0.5}); }

}  // namespace mba::nav
