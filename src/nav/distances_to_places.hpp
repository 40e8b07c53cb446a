#pragma once

#include <optional>
#include <vector>

#include "geometry/vec2.hpp"
#include "nav/cost_map.hpp"
#include "nav/grid_search.hpp"
#include "nav/sweep_cache.hpp"
#include "nav/waypoints.hpp"

namespace mba::nav {

// The length of the shortest path from any point of the map to each
// waypoint: one full sweep from every waypoint (from `sweeps`, which must
// outlive it), so that asking
// "how far is the robot from each place" costs a lookup per waypoint, not
// a search. The planner uses it to make the robot's pose a place of its own
// when it is at no waypoint (a move under way keeps its progress).
class DistancesToPlaces {
 public:
  DistancesToPlaces(SweepCache& sweeps, const std::vector<Waypoint>& waypoints);

  [[nodiscard]] std::size_t size() const { return sweeps_.size(); }
  // Metres to each waypoint, in the order given; nothing where no path
  // leads (or the point is off the map, or walled in).
  [[nodiscard]] std::vector<std::optional<double>> from(Vec2 point) const;

 private:
  const CostMap* map_;
  std::vector<const CostSweep*> sweeps_;  // null for a waypoint off the map
};

}  // namespace mba::nav
