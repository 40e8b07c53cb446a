// The simulator: one laser scan, and the real-time factor of the robot
// alone. docs/PERFORMANCE.md has the figures and the targets.
#include <benchmark/benchmark.h>

#include <cmath>

#include "nav/waypoints.hpp"
#include "sim/simulator.hpp"

namespace mba::sim {
namespace {

const nav::WaypointMap& office() {
  static const nav::WaypointMap wm = nav::load_waypoints(MBA_SOURCE_DIR "/maps/office.waypoints.yaml");
  return wm;
}

void BM_LaserScan(benchmark::State& state) {
  SimulatorConfig config;
  config.laser.beams = static_cast<int>(state.range(0));
  Simulator sim{World{office().map.grid}, config, {office().at("p4").position, 0.0}};
  for (auto _ : state) benchmark::DoNotOptimize(sim.scan());
}
BENCHMARK(BM_LaserScan)->Arg(181)->Arg(360)->Unit(benchmark::kMicrosecond);

// Steps of 20 ms for the robot alone (motion, collision checks, odometry,
// battery), driving around the corridor; reports simulated seconds per
// wall second.
void BM_RobotRealTimeFactor(benchmark::State& state) {
  SimulatorConfig config;
  Simulator sim{World{office().map.grid}, config, {office().at("p4").position, 0.0}};
  int i = 0;
  for (auto _ : state) {
    sim.command(0.4, 0.6 * std::sin(++i * 0.01));
    sim.step();
  }
  state.counters["real_time_factor"] = benchmark::Counter(
      to_seconds(config.step) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RobotRealTimeFactor);

}  // namespace
}  // namespace mba::sim
