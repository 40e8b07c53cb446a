#pragma once

#include <cstddef>
#include <memory>
#include <mutex>
#include <unordered_map>

#include "nav/cost_map.hpp"
#include "nav/grid_search.hpp"

namespace mba::nav {

// The full cost sweeps of one map, each made the first time it is asked for
// and kept for the run: the planner's distance table, the robot's distances
// to places and Survive's way to the dock all start sweeps from the same
// waypoints, and a sweep of a whole map is the dearest thing a run does at
// its start. Nothing is swept that nobody asks for (a run without the
// planner asks for none). Safe to ask from several threads.
class SweepCache {
 public:
  // `map` must outlive the cache.
  explicit SweepCache(const CostMap& map) : map_(&map) {}

  [[nodiscard]] const CostMap& map() const { return *map_; }
  // The sweep from `start` over the whole map, shortest paths (no wall
  // penalty). The reference stays valid as long as the cache.
  [[nodiscard]] const CostSweep& from(Cell start);
  // How many sweeps have been made: what the cache saved is measurable.
  [[nodiscard]] std::size_t made() const;

 private:
  const CostMap* map_;
  mutable std::mutex mutex_;
  std::unordered_map<std::size_t, std::unique_ptr<const CostSweep>> sweeps_;  // by the start's cell index
};

}  // namespace mba::nav
