#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace mba {

// Time in MBA is counted from the start of a mission, in microseconds, so
// that simulated runs add integers and stay exact and deterministic. The same
// types serve wall-clock runs: a Clock maps its own epoch onto mission time.
using Duration = std::chrono::microseconds;

struct MissionEpoch {
  using duration = Duration;
  using rep = duration::rep;
  using period = duration::period;
  using time_point = std::chrono::time_point<MissionEpoch, Duration>;
  static constexpr bool is_steady = true;
};

using TimePoint = MissionEpoch::time_point;

[[nodiscard]] constexpr TimePoint mission_start() { return TimePoint{Duration{0}}; }

[[nodiscard]] Duration seconds(double s);
[[nodiscard]] double to_seconds(Duration d);
[[nodiscard]] double to_seconds(TimePoint t);
[[nodiscard]] TimePoint at_seconds(double s);

// "mm:ss" as in the paper's tables; minutes grow past 59 ("75:10").
// Fractions of a second are truncated.
[[nodiscard]] std::string format_mm_ss(TimePoint t);

// Reads "mm:ss", "m:ss.s" or plain seconds ("200", "12.5"). Returns nothing
// when the text is neither, or when seconds are not in [0, 60).
[[nodiscard]] std::optional<TimePoint> parse_mission_time(std::string_view text);

}  // namespace mba
