#pragma once

#include <vector>

#include "nav/occupancy_grid.hpp"

namespace mba::nav {

// For every cell, the Euclidean distance (metres) from its centre to the
// centre of the nearest obstacle cell: occupied, and unknown when
// `unknown_is_obstacle`. Exact (Felzenszwalb and Huttenlocher's transform),
// in time linear in the number of cells. Inflation and the localizer's
// likelihood field both read it.
class DistanceField {
 public:
  DistanceField() = default;
  explicit DistanceField(const OccupancyGrid& grid, bool unknown_is_obstacle = true);

  [[nodiscard]] double at(Cell c) const { return distances_[index(c)]; }
  // Off the map counts as touching an obstacle: 0.
  [[nodiscard]] double at_world(Vec2 p) const;
  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  [[nodiscard]] const OccupancyGrid& grid_frame() const { return frame_; }

 private:
  [[nodiscard]] std::size_t index(Cell c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(c.x);
  }
  int width_ = 0;
  int height_ = 0;
  OccupancyGrid frame_;  // an empty grid of the same geometry, for coordinate conversions
  std::vector<float> distances_;
};

}  // namespace mba::nav
