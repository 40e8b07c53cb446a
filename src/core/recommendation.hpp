#pragma once

#include <cstdint>
#include <string_view>

#include "core/sources.hpp"

namespace mba {

// The paper's rec: a source finds a task desirable (+1), undesirable (-1),
// or has no opinion (0, the same as never having recommended it).
enum class Recommendation : std::int8_t { Discourage = -1, Neutral = 0, Recommend = 1 };

[[nodiscard]] constexpr int value_of(Recommendation r) { return static_cast<int>(r); }
[[nodiscard]] std::string_view to_string(Recommendation r);

struct SourceRecommendation {
  SourceId source;
  Recommendation value = Recommendation::Neutral;
  friend bool operator==(const SourceRecommendation&, const SourceRecommendation&) = default;
};

}  // namespace mba
