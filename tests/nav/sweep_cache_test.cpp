#include <gtest/gtest.h>

#include "nav/distance_table.hpp"
#include "nav/distances_to_places.hpp"
#include "nav/grid_search.hpp"
#include "nav/sweep_cache.hpp"
#include "nav/waypoints.hpp"

namespace mba::nav {
namespace {

class SharedSweeps : public ::testing::Test {
 protected:
  WaypointMap wm = load_waypoints(MBA_SOURCE_DIR "/maps/office.waypoints.yaml");
  CostMap costs{wm.map.grid, {.robot_radius = 0.32}};
  Cell cell(const std::string& name) const { return *wm.map.grid.cell_of(wm.at(name).position); }
};

TEST_F(SharedSweeps, TheTableFromSharedSweepsHasTheLengthsOfTheShortestPaths) {
  SweepCache sweeps{costs};
  const DistanceTable table{sweeps, wm.waypoints};
  ASSERT_EQ(table.size(), 8U);
  for (const auto& from : wm.waypoints)
    for (const auto& to : wm.waypoints) {
      const auto path = find_path(costs, cell(from.name), cell(to.name));
      ASSERT_TRUE(path) << from.name << " -> " << to.name;
      // Both add the same fixed-point steps: the lengths are equal, not close.
      EXPECT_EQ(*table.between(from.name, to.name), path->cost) << from.name << " -> " << to.name;
    }
}

TEST_F(SharedSweeps, TheTableAndTheDistancesToPlacesShareOneSweepPerWaypoint) {
  SweepCache sweeps{costs};
  EXPECT_EQ(sweeps.made(), 0U);
  const DistanceTable table{sweeps, wm.waypoints};
  EXPECT_EQ(sweeps.made(), wm.waypoints.size());
  const DistancesToPlaces to_places{sweeps, wm.waypoints};
  const DistanceTable again{sweeps, wm.waypoints};
  EXPECT_EQ(sweeps.made(), wm.waypoints.size()) << "no waypoint swept twice";
  // From a waypoint, the distances to the places are the table's row.
  const auto row = to_places.from(wm.at("p3").position);
  ASSERT_EQ(row.size(), wm.waypoints.size());
  for (std::size_t j = 0; j < row.size(); ++j) EXPECT_EQ(row[j], table.between(table.index_of("p3"), j));
}

TEST_F(SharedSweeps, AWaypointTheInflationCoversIsJoinedToNothingAndSweptFromNowhere) {
  // A waypoint on a wall's cell: no path starts or ends there.
  std::vector<Waypoint> points = wm.waypoints;
  OccupancyGrid walled = wm.map.grid;
  walled.set(cell("p3"), OccupancyGrid::kOccupied);
  const CostMap walled_costs{walled, {.robot_radius = 0.32}};
  SweepCache sweeps{walled_costs};
  const DistanceTable table{sweeps, points};
  const std::size_t p3 = table.index_of("p3");
  for (std::size_t j = 0; j < table.size(); ++j) {
    EXPECT_FALSE(table.between(p3, j)) << points[j].name;
    EXPECT_FALSE(table.between(j, p3)) << points[j].name;
  }
  EXPECT_TRUE(table.between("p1", "p6"));
  EXPECT_EQ(sweeps.made(), points.size() - 1);
}

TEST_F(SharedSweeps, ASweepFromOffTheMapIsRefused) {
  SweepCache sweeps{costs};
  EXPECT_THROW((void)sweeps.from({-1, 0}), std::out_of_range);
  EXPECT_THROW((void)sweeps.from({wm.map.grid.width(), 0}), std::out_of_range);
}

}  // namespace
}  // namespace mba::nav
