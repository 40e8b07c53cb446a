#include "motivations/speed_estimate.hpp"

namespace mba {

void SpeedEstimate::moving(const std::string& key, double seconds, double metres) {
  if (leg_ && leg_->key == key) return;
  leg_ = Leg{key, seconds, metres};
}

void SpeedEstimate::arrived(double seconds) {
  if (!leg_) return;
  const double took = seconds - leg_->began;
  if (leg_->metres >= kMinLeg && took > 0.0) {
    metres_ += leg_->metres;
    seconds_ += took;
  }
  leg_.reset();
}

std::optional<double> SpeedEstimate::speed() const {
  if (metres_ < kMinMetres || seconds_ <= 0.0) return std::nullopt;
  return metres_ / seconds_;
}

}  // namespace mba
