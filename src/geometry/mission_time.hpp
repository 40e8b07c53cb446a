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

// The longest time or duration MBA reads (about 31 years): far past any
// mission, far inside what microseconds in 64 bits hold (292,000 years).
inline constexpr double kMaxMissionSeconds = 1e9;

// Throws std::out_of_range for a value that is not finite or lies beyond
// 1000 x kMaxMissionSeconds either way: converted, it would wrap.
[[nodiscard]] Duration seconds(double s);
[[nodiscard]] double to_seconds(Duration d);
[[nodiscard]] double to_seconds(TimePoint t);
[[nodiscard]] TimePoint at_seconds(double s);

// "mm:ss" as in the paper's tables; minutes grow past 59 ("75:10").
// Fractions of a second are truncated.
[[nodiscard]] std::string format_mm_ss(TimePoint t);

// Reads "mm:ss", "m:ss.s" or plain seconds ("200", "12.5"). Returns nothing
// when the text is neither, when seconds are not in [0, 60), or when the
// time is past kMaxMissionSeconds.
[[nodiscard]] std::optional<TimePoint> parse_mission_time(std::string_view text);

}  // namespace mba
