#pragma once

#include <string_view>

#include "viz/canvas.hpp"

namespace mba::viz {

// Colours that tell apart the paper's sources and behaviors in both
// pictures; anything else gets a colour from a fixed cycle, by name.
[[nodiscard]] Colour source_colour(std::string_view source);
[[nodiscard]] Colour behavior_colour(std::string_view behavior);

}  // namespace mba::viz
