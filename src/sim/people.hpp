#pragma once

#include <optional>
#include <vector>

#include "geometry/mission_time.hpp"
#include "geometry/vec2.hpp"

namespace mba::sim {

struct RoutePoint {
  Vec2 at;
  double wait_s = 0.0;  // standing here before walking on (standing in the way)
};

// A person walking a route at a steady speed, from a start time. Before it
// the person waits at the first point; after the last point they stay there
// (or, with `loop`, walk back to the first and round again).
struct Person {
  std::vector<RoutePoint> route;
  double speed = 1.0;  // m/s
  TimePoint start;
  double radius = 0.25;
  bool loop = false;

  // Where the person is at `t`: a pure function of time, so a run is
  // deterministic whatever the step.
  [[nodiscard]] Vec2 position_at(TimePoint t) const;
};

}  // namespace mba::sim
