#pragma once

#include "geometry/vec2.hpp"

namespace mba {

// The distance from p to the segment from a to b.
[[nodiscard]] double distance_to_segment(Vec2 p, Vec2 a, Vec2 b);

}  // namespace mba
