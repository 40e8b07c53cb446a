#include "nav/distances_to_places.hpp"

namespace mba::nav {

DistancesToPlaces::DistancesToPlaces(SweepCache& sweeps, const std::vector<Waypoint>& waypoints) : map_(&sweeps.map()) {
  for (const auto& w : waypoints) {
    const auto cell = map_->grid().cell_of(w.position);
    const auto start = cell ? nearest_traversable(*map_, *cell, 1.0) : std::nullopt;
    sweeps_.push_back(start ? &sweeps.from(*start) : nullptr);
  }
}

std::vector<std::optional<double>> DistancesToPlaces::from(Vec2 point) const {
  std::vector<std::optional<double>> out(sweeps_.size());
  const auto cell = map_->grid().cell_of(point);
  // The robot may stand a little inside the inflation, as a path's start may.
  const auto start = cell ? nearest_traversable(*map_, *cell, 1.0) : std::nullopt;
  if (!start) return out;
  for (std::size_t i = 0; i < sweeps_.size(); ++i) {
    // Paths on the grid are the same both ways: the sweep from the
    // waypoint gives the length from the point.
    if (sweeps_[i] != nullptr && sweeps_[i]->reachable(*start)) out[i] = sweeps_[i]->cost_to(*start);
  }
  return out;
}

}  // namespace mba::nav
