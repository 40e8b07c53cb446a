#pragma once

#include <cstddef>
#include <string_view>

#include "viz/canvas.hpp"

namespace mba::viz {

// Colours that tell apart the paper's sources and behaviors in both
// pictures; anything else gets a colour from a fixed cycle, by name.
[[nodiscard]] Colour source_colour(std::string_view source);
[[nodiscard]] Colour behavior_colour(std::string_view behavior);
// A hash of a name that is the same in every run (std::hash need not be),
// for colours picked by name.
[[nodiscard]] std::size_t stable_hash(std::string_view name);

}  // namespace mba::viz
