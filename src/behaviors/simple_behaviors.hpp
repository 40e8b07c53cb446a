#pragma once

#include "core/behavior.hpp"
#include "core/plugin_registry.hpp"
#include "core/settings.hpp"

namespace mba::behaviors {

// Move: a constant forward velocity. Settings: speed (m/s, 0.3).
class Move final : public Behavior {
 public:
  explicit Move(Settings& settings);
  BehaviorOutput compute(const Percepts& percepts, TimePoint now) override;

 private:
  double speed_;
};

// Rest: stop the robot and keep it there. It never finishes by itself: the
// motivation that wants the robot to stay decides when it may go.
class Rest final : public Behavior {
 public:
  BehaviorOutput compute(const Percepts& percepts, TimePoint now) override;
};

}  // namespace mba::behaviors
