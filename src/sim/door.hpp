#pragma once

#include <vector>

#include "geometry/mission_time.hpp"
#include "geometry/segment.hpp"
#include "geometry/vec2.hpp"

namespace mba::sim {

// A door as a segment across an opening: it blocks the robot and the laser
// while closed. It starts open or closed and changes at the given times.
struct Door {
  Vec2 a;
  Vec2 b;
  bool initially_closed = false;
  std::vector<TimePoint> toggles;  // in time order

  [[nodiscard]] bool closed_at(TimePoint t) const;
};

}  // namespace mba::sim
