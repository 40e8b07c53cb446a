#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "nav/distance_table.hpp"
#include "nav/grid_search.hpp"
#include "nav/path_smoothing.hpp"
#include "nav/waypoints.hpp"

namespace mba::nav {
namespace {

OccupancyGrid random_grid(int w, int h, double density, unsigned seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution wall(density);
  OccupancyGrid grid{w, h, 0.1};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) grid.set({x, y}, wall(rng) ? OccupancyGrid::kOccupied : OccupancyGrid::kFree);
  }
  return grid;
}

TEST(DistanceField, IsExactEuclideanDistanceToTheNearestObstacleCentre) {
  OccupancyGrid grid{50, 40, 0.1};
  grid.set({10, 10}, OccupancyGrid::kOccupied);
  grid.set({40, 30}, OccupancyGrid::kOccupied);
  const DistanceField field{grid};
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 50; ++x) {
      const double expected = 0.1 * std::min(std::hypot(x - 10, y - 10), std::hypot(x - 40, y - 30));
      ASSERT_NEAR(field.at({x, y}), expected, 1e-5) << x << "," << y;
    }
  }
  EXPECT_DOUBLE_EQ(field.at_world({-1.0, 0.0}), 0.0) << "off the map touches an obstacle";
}

TEST(DistanceField, CountsUnknownAsObstacleUnlessTold) {
  OccupancyGrid grid{5, 1, 1.0};
  grid.set({0, 0}, OccupancyGrid::kUnknown);
  EXPECT_DOUBLE_EQ(DistanceField(grid).at({4, 0}), 4.0);
  EXPECT_GT(DistanceField(grid, false).at({4, 0}), 1e6);
}

TEST(CostMap, InflatesByTheRobotsRadiusAndCostsGrowNearWalls) {
  OccupancyGrid grid{100, 10, 0.05};
  for (int y = 0; y < 10; ++y) grid.set({0, y}, OccupancyGrid::kOccupied);
  const CostMap map{grid, {.robot_radius = 0.3, .inflation_radius = 1.0, .cost_scaling = 3.0}};
  // Clearance of cell x is 0.05 x - 0.025 from the wall's face.
  EXPECT_FALSE(map.traversable({6, 5}));  // clearance 0.275
  EXPECT_TRUE(map.traversable({7, 5}));   // clearance 0.325
  EXPECT_NEAR(map.cost({7, 5}), std::exp(-3.0 * 0.025), 1e-6);
  EXPECT_GT(map.cost({7, 5}), map.cost({10, 5}));
  EXPECT_FLOAT_EQ(map.cost({50, 5}), 0.0F);
  EXPECT_THROW(CostMap(grid, {.robot_radius = 1.0, .inflation_radius = 0.5}), std::invalid_argument);
}

TEST(GridSearch, AStarFindsWhatDijkstraFindsOnRandomGrids) {
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const OccupancyGrid grid = random_grid(60, 45, 0.25, seed);
    const CostMap map{grid, {.robot_radius = 0.0, .inflation_radius = 0.3}};
    std::mt19937 rng(seed * 7);
    std::uniform_int_distribution<int> x(0, 59);
    std::uniform_int_distribution<int> y(0, 44);
    for (int pair = 0; pair < 10; ++pair) {
      const Cell a{x(rng), y(rng)};
      const Cell b{x(rng), y(rng)};
      for (double penalty : {0.0, 2.0}) {
        const CostSweep sweep{map, a, {.wall_penalty = penalty}};
        const auto path = find_path(map, a, b, {.wall_penalty = penalty});
        ASSERT_EQ(path.has_value(), sweep.reachable(b)) << "seed " << seed;
        if (!path) continue;
        EXPECT_EQ(path->cost, sweep.cost_to(b)) << "seed " << seed << " penalty " << penalty;
        EXPECT_EQ(path->cells.front(), a);
        EXPECT_EQ(path->cells.back(), b);
        if (penalty == 0.0) {
          EXPECT_NEAR(path->length_m, path->cost, 1e-5 * path->length_m) << "diagonals cost 1.4142 cells";
        }
      }
    }
  }
}

TEST(GridSearch, SaysSoWhenThereIsNoPath) {
  OccupancyGrid grid{20, 20, 0.1};
  for (int y = 0; y < 20; ++y) grid.set({10, y}, OccupancyGrid::kOccupied);
  const CostMap map{grid, {.robot_radius = 0.0, .inflation_radius = 0.1}};
  EXPECT_FALSE(find_path(map, {2, 2}, {15, 15}));
  EXPECT_FALSE(find_path(map, {2, 2}, {10, 5})) << "the goal is in the wall";
  EXPECT_FALSE(CostSweep(map, {2, 2}).path_to({15, 15}));
  EXPECT_TRUE(find_path(map, {2, 2}, {8, 17}));
}

TEST(GridSearch, DiagonalStepsDoNotCutCorners) {
  OccupancyGrid grid{3, 3, 1.0};
  const CostMap open{grid, {.robot_radius = 0.0, .inflation_radius = 0.0}};
  EXPECT_NEAR(find_path(open, {0, 0}, {2, 1})->length_m, std::sqrt(2.0) + 1.0, 1e-9) << "diagonal, then across";
  grid.set({1, 0}, OccupancyGrid::kOccupied);
  const CostMap blocked{grid, {.robot_radius = 0.0, .inflation_radius = 0.0}};
  EXPECT_NEAR(find_path(blocked, {0, 0}, {2, 1})->length_m, 3.0, 1e-9) << "up and across: no diagonal past the corner";
}

class Office : public ::testing::Test {
 protected:
  WaypointMap wm = load_waypoints(MBA_SOURCE_DIR "/maps/office.waypoints.yaml");
  CostMap costs{wm.map.grid, {.robot_radius = 0.3}};
};

TEST_F(Office, TheDistanceTableIsSymmetricAndMeetsTheTriangleInequality) {
  const DistanceTable table{costs, wm.waypoints};
  ASSERT_EQ(table.size(), 8U);
  for (std::size_t i = 0; i < table.size(); ++i) {
    EXPECT_DOUBLE_EQ(*table.between(i, i), 0.0);
    for (std::size_t j = 0; j < table.size(); ++j) {
      ASSERT_TRUE(table.between(i, j));
      EXPECT_NEAR(*table.between(i, j), *table.between(j, i), 1e-9);
      EXPECT_GE(*table.between(i, j), distance(wm.waypoints[i].position, wm.waypoints[j].position) - 1e-9);
      for (std::size_t k = 0; k < table.size(); ++k) {
        EXPECT_LE(*table.between(i, j), *table.between(i, k) + *table.between(k, j) + 1e-9);
      }
    }
  }
  EXPECT_THROW((void)table.between("p1", "p99"), std::out_of_range);
}

TEST_F(Office, SmoothedPathsAreShorterAndClear) {
  for (const auto& [from, to] :
       std::vector<std::pair<std::string, std::string>>{{"p1", "p6"}, {"p3", "p8"}, {"p5", "p7"}}) {
    const auto grid_path = find_path(costs, *wm.map.grid.cell_of(wm.at(from).position),
                                     *wm.map.grid.cell_of(wm.at(to).position), {.wall_penalty = 1.0});
    ASSERT_TRUE(grid_path);
    const auto poses = smooth_path(costs, *grid_path);
    EXPECT_LE(path_length(poses), grid_path->length_m + 1e-9);
    EXPECT_LT(poses.size(), grid_path->cells.size());
    for (std::size_t i = 1; i < poses.size(); ++i) {
      EXPECT_TRUE(line_of_sight(costs, poses[i - 1].position, poses[i].position));
    }
    EXPECT_NEAR(distance(poses.back().position, wm.at(to).position), 0.0, 0.05);
  }
}

}  // namespace
}  // namespace mba::nav
