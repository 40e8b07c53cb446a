#include "geometry/angle.hpp"

#include <cmath>

namespace mba {

double normalize_angle(double radians) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  double wrapped = std::fmod(radians, two_pi);
  if (wrapped <= -std::numbers::pi) wrapped += two_pi;
  if (wrapped > std::numbers::pi) wrapped -= two_pi;
  return wrapped;
}

double angle_difference(double to, double from) { return normalize_angle(to - from); }

}  // namespace mba
