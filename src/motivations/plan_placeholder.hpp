#pragma once

#include <atomic>

#include "core/motivation.hpp"

namespace mba {

// Plan (rational): where a planner influences the robot. This one can be
// switched on and off during a run and, until the reactive planner takes
// its place, makes no recommendation: with it on or off, Select Task drives
// the choices.
class PlanPlaceholder final : public Motivation {
 public:
  explicit PlanPlaceholder(bool enabled) : enabled_(enabled) {}
  SourceKind kind() const override { return SourceKind::Rational; }
  Duration period() const override { return seconds(1.0); }
  void tick(MotivationContext&) override {}

  void set_enabled(bool on) { enabled_ = on; }
  [[nodiscard]] bool enabled() const { return enabled_; }

 private:
  std::atomic<bool> enabled_;
};

}  // namespace mba
