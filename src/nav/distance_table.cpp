#include "nav/distance_table.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "nav/grid_search.hpp"

namespace mba::nav {

DistanceTable::DistanceTable(SweepCache& sweeps, const std::vector<Waypoint>& waypoints) { fill(sweeps, waypoints); }

DistanceTable::DistanceTable(const CostMap& map, const std::vector<Waypoint>& waypoints) {
  SweepCache sweeps{map};  // its own, dropped once the table is made
  fill(sweeps, waypoints);
}

void DistanceTable::fill(SweepCache& sweeps, const std::vector<Waypoint>& waypoints) {
  const CostMap& map = sweeps.map();
  const std::size_t n = waypoints.size();
  metres_.assign(n * n, std::numeric_limits<double>::infinity());
  std::vector<std::optional<Cell>> cells;
  for (const auto& w : waypoints) {
    names_.push_back(w.name);
    cells.push_back(map.grid().cell_of(w.position));
  }
  for (std::size_t i = 0; i < n; ++i) {
    // A sweep from a cell the inflation covers reaches nothing.
    if (!cells[i] || !map.traversable(*cells[i])) continue;
    const CostSweep& sweep = sweeps.from(*cells[i]);
    for (std::size_t j = 0; j < n; ++j) {
      if (cells[j] && sweep.reachable(*cells[j])) metres_[i * n + j] = sweep.cost_to(*cells[j]);
    }
  }
}

std::optional<double> DistanceTable::between(std::size_t from, std::size_t to) const {
  const double d = metres_.at(from * names_.size() + to);
  if (std::isinf(d)) return std::nullopt;
  return d;
}

std::size_t DistanceTable::index_of(const std::string& name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end()) throw std::out_of_range(fmt::format("unknown waypoint '{}'", name));
  return static_cast<std::size_t>(it - names_.begin());
}

std::optional<double> DistanceTable::between(const std::string& from, const std::string& to) const {
  return between(index_of(from), index_of(to));
}

}  // namespace mba::nav
