#pragma once

#include <optional>
#include <string>
#include <vector>

#include "nav/cost_map.hpp"
#include "nav/sweep_cache.hpp"
#include "nav/waypoints.hpp"

namespace mba::nav {

// The planner's world model: the length of the shortest path between every
// pair of waypoints (the paper's "table of distances for the shortest paths
// between all pairs of waypoints"), from one Dijkstra sweep per waypoint
// over the inflated grid (a waypoint whose cell the inflation covers is
// joined to nothing). Lengths are of 8-connected grid paths, so they
// may exceed the smoothed paths the robot drives by a few per cent: a
// planner that reads them errs on the side of time to spare.
class DistanceTable {
 public:
  // With the sweeps of `sweeps`, made there if they are not yet.
  DistanceTable(SweepCache& sweeps, const std::vector<Waypoint>& waypoints);
  // With sweeps of its own, dropped once the table is made.
  DistanceTable(const CostMap& map, const std::vector<Waypoint>& waypoints);

  [[nodiscard]] const std::vector<std::string>& names() const { return names_; }
  [[nodiscard]] std::size_t size() const { return names_.size(); }
  // Metres; nothing when no path joins them.
  [[nodiscard]] std::optional<double> between(std::size_t from, std::size_t to) const;
  // Throws std::out_of_range for an unknown name.
  [[nodiscard]] std::optional<double> between(const std::string& from, const std::string& to) const;
  [[nodiscard]] std::size_t index_of(const std::string& name) const;

 private:
  void fill(SweepCache& sweeps, const std::vector<Waypoint>& waypoints);

  std::vector<std::string> names_;
  std::vector<double> metres_;  // row-major; infinity where unreachable
};

}  // namespace mba::nav
