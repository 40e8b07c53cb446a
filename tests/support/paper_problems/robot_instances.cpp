#include "paper_problems/robot_instances.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <random>

namespace mba::paper {

RobotInstance make_robot_instance(const RobotInstanceShape& shape) {
  std::mt19937 rng(shape.seed);
  std::uniform_real_distribution<double> x(0.0, 60.0);
  std::uniform_real_distribution<double> y(0.0, 40.0);
  RobotInstance inst;
  std::vector<std::pair<double, double>> points;
  for (int i = 0; i < shape.waypoints; ++i) {
    inst.world.waypoints.push_back(fmt::format("p{}", i + 1));
    points.emplace_back(x(rng), y(rng));
  }
  const auto n = points.size();
  inst.world.distances.assign(n, std::vector<double>(n, 0.0));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      inst.world.distances[i][j] = std::hypot(points[i].first - points[j].first, points[i].second - points[j].second);
  inst.world.speed = 0.5;
  inst.world.message_time = 2.0;
  inst.now = RobotNow{"p1", 0.0, std::nullopt};
  std::uniform_int_distribution<int> place(0, shape.waypoints - 1);
  for (int d = 0; d < shape.deliveries; ++d) {
    const int from = place(rng);
    int to = place(rng);
    if (to == from) to = (from + 1) % shape.waypoints;
    inst.goals.deliveries.push_back(DeliveryGoal{fmt::format("m{}", d + 1),
                                                 inst.world.waypoints[static_cast<std::size_t>(from)],
                                                 inst.world.waypoints[static_cast<std::size_t>(to)]});
  }
  // Windows spread over the first half of the time the deliveries take
  // (about 100 s each), so that routing, not waiting for the last window,
  // decides the makespan; each window is wide enough to be met.
  const double horizon = 50.0 * (shape.deliveries + shape.guards);
  std::uniform_real_distribution<double> start(60.0, std::max(61.0, horizon));
  for (int g = 0; g < shape.guards; ++g) {
    const double s = start(rng);
    inst.goals.guards.push_back(GuardGoal{fmt::format("g{}", g + 1),
                                          inst.world.waypoints[static_cast<std::size_t>(place(rng))], s, 60.0,
                                          s + 60.0 + 240.0});
  }
  return inst;
}

}  // namespace mba::paper
