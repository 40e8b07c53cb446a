#include "nav/cost_map.hpp"

#include <cmath>
#include <stdexcept>

namespace mba::nav {

CostMap::CostMap(const OccupancyGrid& grid, InflationOptions options)
    : grid_(grid), options_(options), distances_(grid), cost_(grid.size()) {
  if (options.robot_radius < 0.0 || options.inflation_radius < options.robot_radius) {
    throw std::invalid_argument("CostMap: need 0 <= robot_radius <= inflation_radius");
  }
  // Distances run centre to centre: an obstacle cell reaches half a cell
  // nearer than its centre.
  const double half_cell = grid.resolution() / 2.0;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const double clearance = distances_.at(grid.cell_at(i)) - half_cell;
    if (!grid.is_free(grid.cell_at(i)) || clearance < options.robot_radius) {
      cost_[i] = -1.0F;
    } else if (clearance < options.inflation_radius) {
      cost_[i] = static_cast<float>(std::exp(-options.cost_scaling * (clearance - options.robot_radius)));
    } else {
      cost_[i] = 0.0F;
    }
  }
}

}  // namespace mba::nav
