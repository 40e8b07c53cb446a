#include "sim/people.hpp"

#include <cmath>

namespace mba::sim {

Vec2 Person::position_at(TimePoint t) const {
  if (route.empty()) return {};
  double left = to_seconds(t - start);
  if (left <= 0.0 || route.size() == 1 || speed <= 0.0) return route.front().at;
  const std::size_t legs = loop ? route.size() : route.size() - 1;
  double lap = 0.0;
  for (std::size_t i = 0; i < legs; ++i) {
    lap += route[i].wait_s + distance(route[i].at, route[(i + 1) % route.size()].at) / speed;
  }
  if (loop && lap > 0.0) left = std::fmod(left, lap);
  for (std::size_t i = 0; i < legs; ++i) {
    const Vec2 from = route[i].at;
    const Vec2 to = route[(i + 1) % route.size()].at;
    if (left <= route[i].wait_s) return from;
    left -= route[i].wait_s;
    const double walk = distance(from, to) / speed;
    if (left <= walk) return from + (to - from) * (left / walk);
    left -= walk;
  }
  return loop ? route.front().at : route.back().at;
}

}  // namespace mba::sim
