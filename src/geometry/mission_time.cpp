#include "geometry/mission_time.hpp"

#include <fmt/format.h>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace mba {

Duration seconds(double s) {
  constexpr double kLimit = 1000.0 * kMaxMissionSeconds;
  if (!(std::abs(s) <= kLimit)) throw std::out_of_range(fmt::format("{} s: not a time MBA can hold", s));
  return Duration{static_cast<Duration::rep>(std::llround(s * 1e6))};
}

double to_seconds(Duration d) { return static_cast<double>(d.count()) / 1e6; }

double to_seconds(TimePoint t) { return to_seconds(t.time_since_epoch()); }

TimePoint at_seconds(double s) { return TimePoint{seconds(s)}; }

std::string format_mm_ss(TimePoint t) {
  const auto whole = std::chrono::duration_cast<std::chrono::seconds>(t.time_since_epoch()).count();
  const auto sign = whole < 0 ? "-" : "";
  const auto magnitude = whole < 0 ? -whole : whole;
  return fmt::format("{}{:02}:{:02}", sign, magnitude / 60, magnitude % 60);
}

namespace {

std::optional<double> parse_non_negative(std::string_view text) {
  if (text.empty()) return std::nullopt;
  double value = 0.0;
  const auto* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  // "-0" parses to -0.0, which is not below zero: the sign is refused as such.
  if (ec != std::errc{} || ptr != end || !std::isfinite(value) || std::signbit(value) || value > kMaxMissionSeconds)
    return std::nullopt;
  return value;
}

}  // namespace

std::optional<TimePoint> parse_mission_time(std::string_view text) {
  const auto colon = text.find(':');
  if (colon == std::string_view::npos) {
    const auto s = parse_non_negative(text);
    return s ? std::optional{at_seconds(*s)} : std::nullopt;
  }
  const auto minutes_text = text.substr(0, colon);
  const auto minutes = parse_non_negative(minutes_text);
  const auto secs = parse_non_negative(text.substr(colon + 1));
  const bool whole_minutes =
      minutes && *minutes == std::floor(*minutes) && minutes_text.find('.') == std::string_view::npos;
  if (!whole_minutes || !secs || *secs >= 60.0 || *minutes * 60.0 + *secs > kMaxMissionSeconds) return std::nullopt;
  return at_seconds(*minutes * 60.0 + *secs);
}

}  // namespace mba
