#pragma once

#include <optional>

#include "geometry/vec2.hpp"

namespace mba {

// The battery's drain per metre driven, as the robot measures it: the
// charge lost while it moves over the distance it moved (what it draws
// standing included, at the speed it drives). Charging and standing still
// do not count. Nothing until enough has been driven to tell.
class DrainEstimate {
 public:
  // A sample of the battery's state of charge and the robot's position.
  void update(double seconds, double battery, Vec2 position);
  [[nodiscard]] std::optional<double> per_metre() const;
  [[nodiscard]] double metres_measured() const { return metres_; }

  static constexpr double kMinMetres = 5.0;     // driven before the figure counts
  static constexpr double kMovingSpeed = 0.05;  // m/s: slower is standing

 private:
  struct Sample {
    double seconds;
    double battery;
    Vec2 position;
  };
  std::optional<Sample> last_;
  double metres_ = 0.0;
  double drop_ = 0.0;
};

}  // namespace mba
