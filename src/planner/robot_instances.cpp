#include "planner/robot_instances.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <unordered_map>

namespace mba::planner {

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

double optimal_makespan(const RobotInstance& inst) {
  const auto& w = inst.world;
  const auto index = [&](const std::string& name) {
    return static_cast<int>(std::ranges::find(w.waypoints, name) - w.waypoints.begin());
  };
  const auto travel = [&](int a, int b) {
    return a == b ? 0.0 : w.distances[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] / w.speed;
  };
  const int deliveries = static_cast<int>(inst.goals.deliveries.size());
  const int tasks = deliveries + static_cast<int>(inst.goals.guards.size());
  const std::uint32_t all = (1U << tasks) - 1U;
  // State: done mask, carried delivery + 1 (0: none), place.
  const auto key = [](std::uint32_t mask, int carried, int at) {
    return (static_cast<std::uint64_t>(mask) << 16) | (static_cast<std::uint64_t>(carried) << 8) |
           static_cast<std::uint64_t>(at);
  };
  using Layer = std::unordered_map<std::uint64_t, double>;
  Layer layer;
  layer[key(0, 0, index(inst.now.at))] = 0.0;
  double best = std::numeric_limits<double>::infinity();
  const auto relax = [](Layer& next, std::uint64_t k, double t) {
    const auto [it, inserted] = next.try_emplace(k, t);
    if (!inserted && t < it->second) it->second = t;
  };
  // Every step (a get, a give, a guard) adds one to progress; layer by layer.
  for (int progress = 0; progress <= deliveries * 2 + tasks; ++progress) {
    Layer next;
    for (const auto& [k, t] : layer) {
      const auto mask = static_cast<std::uint32_t>(k >> 16);
      const int carried = static_cast<int>((k >> 8) & 0xFF);
      const int at = static_cast<int>(k & 0xFF);
      if (mask == all && carried == 0) {
        best = std::min(best, t);
        continue;
      }
      for (int d = 0; d < deliveries; ++d) {
        if ((mask & (1U << d)) != 0) continue;
        const auto& goal = inst.goals.deliveries[static_cast<std::size_t>(d)];
        if (carried == 0) {
          const int from = index(goal.from);
          relax(next, key(mask, d + 1, from), t + travel(at, from) + w.message_time);
        } else if (carried == d + 1) {
          const int to = index(goal.to);
          relax(next, key(mask | (1U << d), 0, to), t + travel(at, to) + w.message_time);
        }
      }
      for (int g = 0; g < tasks - deliveries; ++g) {
        const int bit = deliveries + g;
        if ((mask & (1U << bit)) != 0) continue;
        const auto& guard = inst.goals.guards[static_cast<std::size_t>(g)];
        const int place = index(guard.place);
        const double begin = std::max(t + travel(at, place), guard.start - inst.now.time);
        if (begin + guard.duration > guard.latest_end - inst.now.time) continue;
        relax(next, key(mask | (1U << bit), carried, place), begin + guard.duration);
      }
    }
    layer = std::move(next);
  }
  return best;
}

}  // namespace mba::planner
