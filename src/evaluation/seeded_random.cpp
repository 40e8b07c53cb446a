#include "evaluation/seeded_random.hpp"

#include <limits>

namespace mba::evaluation {

std::int64_t SeededRandom::integer(std::int64_t lo, std::int64_t hi) {
  if (hi <= lo) return lo;
  const std::uint64_t span = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo);
  if (span == std::numeric_limits<std::uint64_t>::max()) return static_cast<std::int64_t>(engine_());
  const std::uint64_t n = span + 1;
  // The largest multiple of n that fits: draws at or above it would favour
  // the small values, so they are drawn again.
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
  std::uint64_t draw = engine_();
  while (draw >= limit) draw = engine_();
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(lo) + draw % n);
}

double SeededRandom::real(double lo, double hi) {
  const double unit = static_cast<double>(engine_() >> 11) * 0x1.0p-53;  // [0, 1), exactly representable
  return lo + (hi - lo) * unit;
}

bool SeededRandom::chance(double p) { return real(0.0, 1.0) < p; }

std::size_t SeededRandom::index(std::size_t n) {
  return static_cast<std::size_t>(integer(0, static_cast<std::int64_t>(n) - 1));
}

}  // namespace mba::evaluation
