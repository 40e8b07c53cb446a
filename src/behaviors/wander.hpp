#pragma once

#include <random>

#include "core/behavior.hpp"
#include "core/plugin_registry.hpp"
#include "core/settings.hpp"

namespace mba::behaviors {

// Wander: random exploration that hits nothing. It drives on at a steady
// speed, picks a new random turn rate every `turn_interval` seconds, and
// turns towards open space well before anything is close (Avoid is the
// safety net, not the steering). Deterministic for its seed.
//
// Settings: speed (0.3 m/s), max_turn (0.6 rad/s), turn_interval (4 s),
// look_ahead (1.5 m), half_width (0.4 m), seed (1).
class Wander final : public Behavior {
 public:
  explicit Wander(Settings& settings);
  BehaviorOutput compute(const Percepts& percepts, TimePoint now) override;

 private:
  double speed_;
  double max_turn_;
  Duration interval_;
  double look_ahead_;
  double half_width_;
  std::mt19937_64 rng_;
  double turn_ = 0.0;
  TimePoint next_change_;
  bool started_ = false;
};

}  // namespace mba::behaviors
