#pragma once

#include <optional>

#include "core/behavior.hpp"
#include "core/plugin_registry.hpp"
#include "core/settings.hpp"
#include "nav/particle_filter.hpp"

namespace mba::behaviors {

// Localize: runs the particle-filter localizer on the map while active. It
// gives no motor command; its pose estimate becomes the pose the other
// modules use. On activation it starts around the current odometry pose.
//
// Settings: particles (200), beams (30), update_distance (0.2 m),
// update_angle (0.5 rad), sigma_hit (0.1 m), initial_sigma_xy (0.2 m),
// initial_sigma_theta (0.1 rad), seed (1).
class Localize final : public Behavior {
 public:
  Localize(const nav::OccupancyGrid& map, Settings& settings);
  void activate(const Parameters& params) override;
  BehaviorOutput compute(const Percepts& percepts, TimePoint now) override;

 private:
  nav::ParticleFilter filter_;
  double sigma_xy_;
  double sigma_theta_;
  bool initialized_ = false;
  std::optional<PoseEstimate> estimate_;  // at the filter's last update
  Pose2 odometry_at_estimate_;
};

}  // namespace mba::behaviors
