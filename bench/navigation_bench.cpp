// Path planning, the waypoint distance table and the localizer.
// docs/PERFORMANCE.md has the figures and the targets.
#include <benchmark/benchmark.h>

#include <random>

#include "nav/distance_table.hpp"
#include "nav/grid_search.hpp"
#include "nav/particle_filter.hpp"
#include "nav/path_smoothing.hpp"
#include "nav/waypoints.hpp"
#include "sim/simulator.hpp"

namespace mba::nav {
namespace {

const WaypointMap& office() {
  static const WaypointMap wm = load_waypoints(MBA_SOURCE_DIR "/maps/office.waypoints.yaml");
  return wm;
}

void BM_AStarAcrossTheOffice(benchmark::State& state) {
  const CostMap costs{office().map.grid, {.robot_radius = 0.3}};
  const Cell from = *office().map.grid.cell_of(office().at("p5").position);
  const Cell to = *office().map.grid.cell_of(office().at("p7").position);
  SearchWorkspace workspace;  // a robot's planner keeps its scratch memory between plans
  for (auto _ : state) {
    auto path = find_path(costs, from, to, {.wall_penalty = 1.0}, workspace);
    benchmark::DoNotOptimize(smooth_path(costs, *path));
  }
}
BENCHMARK(BM_AStarAcrossTheOffice)->Unit(benchmark::kMillisecond);

// 1000 x 1000 cells with random boxes of 5 to 40 cells a side, corner to
// corner: 400 boxes cover about 18% of the area, 1200 about 45%.
void BM_AStarAcrossAThousandByThousandGrid(benchmark::State& state) {
  OccupancyGrid grid{1000, 1000, 0.05};
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> at(20, 960);
  std::uniform_int_distribution<int> size(5, 40);
  for (int k = 0; k < state.range(0); ++k) {
    const int x0 = at(rng);
    const int y0 = at(rng);
    const int w = size(rng);
    const int h = size(rng);
    for (int y = y0; y < y0 + h; ++y) {
      for (int x = x0; x < x0 + w; ++x) grid.set({x, y}, OccupancyGrid::kOccupied);
    }
  }
  const CostMap costs{grid, {.robot_radius = 0.0, .inflation_radius = 0.0}};
  std::size_t occupied = 0;
  for (std::int8_t v : grid.data()) occupied += v > 0 ? 1 : 0;
  SearchWorkspace workspace;
  for (auto _ : state) {
    auto path = find_path(costs, {2, 2}, {997, 997}, {}, workspace);
    if (!path) state.SkipWithError("no path");
    benchmark::DoNotOptimize(path);
  }
  state.counters["occupied_pct"] = 100.0 * static_cast<double>(occupied) / static_cast<double>(grid.size());
}
BENCHMARK(BM_AStarAcrossAThousandByThousandGrid)->Arg(400)->Arg(1200)->Unit(benchmark::kMillisecond);

// The same size with nothing in the way: the heuristic is exact.
void BM_AStarAcrossAnEmptyThousandByThousandGrid(benchmark::State& state) {
  const CostMap costs{OccupancyGrid{1000, 1000, 0.05}, {.robot_radius = 0.0, .inflation_radius = 0.0}};
  SearchWorkspace workspace;
  for (auto _ : state) benchmark::DoNotOptimize(find_path(costs, {2, 2}, {997, 600}, {}, workspace));
}
BENCHMARK(BM_AStarAcrossAnEmptyThousandByThousandGrid)->Unit(benchmark::kMillisecond);

void BM_WaypointDistanceTable(benchmark::State& state) {
  const CostMap costs{office().map.grid, {.robot_radius = 0.3}};
  for (auto _ : state) benchmark::DoNotOptimize(DistanceTable(costs, office().waypoints));
}
BENCHMARK(BM_WaypointDistanceTable)->Unit(benchmark::kMillisecond);

void BM_LocalizerUpdate(benchmark::State& state) {
  LocalizerOptions options;
  options.particles = static_cast<int>(state.range(0));
  options.laser.beams = static_cast<int>(state.range(1));
  ParticleFilter filter{office().map.grid, options, 1};
  const Pose2 start{office().at("p4").position, 0.0};
  filter.initialize(start, 0.2, 0.2, 0.1);
  sim::Simulator sim{sim::World{office().map.grid}, {}, start};
  const auto reading = sim.scan();
  const RangeScan scan{reading.angle_min, reading.angle_increment, reading.range_max, reading.ranges};
  Pose2 odometry = start;
  for (auto _ : state) {
    const Pose2 next = odometry.compose({{0.06, 0.0}, 0.0});  // enough motion to update every time
    filter.update(next, scan);
    odometry = next;
  }
}
BENCHMARK(BM_LocalizerUpdate)->Args({1000, 60})->Args({300, 40})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mba::nav
