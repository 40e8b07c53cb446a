#include "motivations/drain_estimate.hpp"

namespace mba {

void DrainEstimate::update(double seconds, double battery, Vec2 position) {
  const Sample now{seconds, battery, position};
  if (!last_ || seconds <= last_->seconds) {
    last_ = now;
    return;
  }
  const double dt = seconds - last_->seconds;
  const double moved = distance(position, last_->position);
  const double drop = last_->battery - battery;
  // A rise is charging; a jump of the position (relocalised) is no driving.
  if (drop >= 0.0 && moved / dt >= kMovingSpeed && moved / dt < 5.0) {
    metres_ += moved;
    drop_ += drop;
  }
  last_ = now;
}

std::optional<double> DrainEstimate::per_metre() const {
  if (metres_ < kMinMetres) return std::nullopt;
  return drop_ / metres_;
}

}  // namespace mba
