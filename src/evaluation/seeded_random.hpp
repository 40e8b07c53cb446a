#pragma once

#include <cstddef>
#include <cstdint>
#include <random>

namespace mba::evaluation {

// Draws from std::mt19937_64, whose sequence the standard fixes, by rules
// written out here: the standard library's distributions may differ from
// one implementation to another, and a generated scenario must be the same
// file for the same seed everywhere.
class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed) : engine_(seed) {}

  // A whole number in [lo, hi], each equally likely (by rejection, so no
  // value is favoured by the modulo).
  [[nodiscard]] std::int64_t integer(std::int64_t lo, std::int64_t hi);
  // A number in [lo, hi), from the top 53 bits of one draw.
  [[nodiscard]] double real(double lo, double hi);
  // True with probability p.
  [[nodiscard]] bool chance(double p);
  // An index in [0, n): n must be positive.
  [[nodiscard]] std::size_t index(std::size_t n);

 private:
  std::mt19937_64 engine_;
};

}  // namespace mba::evaluation
