#pragma once

#include <numbers>

namespace mba {

// Wraps an angle into (-pi, pi], so that differences of headings compare
// the short way round.
[[nodiscard]] double normalize_angle(double radians);

// The signed smallest rotation that takes heading `from` to heading `to`.
[[nodiscard]] double angle_difference(double to, double from);

[[nodiscard]] constexpr double deg_to_rad(double degrees) { return degrees * std::numbers::pi / 180.0; }
[[nodiscard]] constexpr double rad_to_deg(double radians) { return radians * 180.0 / std::numbers::pi; }

}  // namespace mba
