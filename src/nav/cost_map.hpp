#pragma once

#include <vector>

#include "nav/distance_field.hpp"

namespace mba::nav {

struct InflationOptions {
  double robot_radius = 0.3;      // metres; closer to an obstacle than this is a collision
  double inflation_radius = 1.0;  // metres; beyond this, no cost
  double cost_scaling = 3.0;      // how fast the cost falls off beyond the robot's radius
};

// The grid as the path planner sees it: cells the robot's centre cannot be
// in (lethal), and for the others a cost in [0, 1) that grows near walls, so
// that paths keep their distance when they can.
class CostMap {
 public:
  CostMap(const OccupancyGrid& grid, InflationOptions options = {});

  [[nodiscard]] const OccupancyGrid& grid() const { return grid_; }
  [[nodiscard]] const DistanceField& distances() const { return distances_; }
  [[nodiscard]] const InflationOptions& options() const { return options_; }
  [[nodiscard]] bool traversable(Cell c) const { return grid_.contains(c) && cost_[grid_.index(c)] >= 0.0F; }
  // -1 for lethal cells.
  [[nodiscard]] float cost(Cell c) const { return cost_[grid_.index(c)]; }
  [[nodiscard]] float cost_at(std::size_t index) const { return cost_[index]; }

 private:
  OccupancyGrid grid_;
  InflationOptions options_;
  DistanceField distances_;
  std::vector<float> cost_;
};

}  // namespace mba::nav
