#pragma once

#include <set>

#include "core/motivation.hpp"

namespace mba {

// Survive (instinctual): the robot's physical integrity. It always
// recommends Avoid; when the battery runs low it adds a Recharge task and,
// until it is done, discourages every other stay and journey, so that
// charging preempts everything else.
//
// Settings: low_battery (0.25), period (0.5 s).
class Survive final : public Motivation {
 public:
  explicit Survive(const PluginConfig& config);
  SourceKind kind() const override { return SourceKind::Instinctual; }
  Duration period() const override { return period_; }
  void start(MotivationContext& context) override;
  void tick(MotivationContext& context) override;

 private:
  double low_battery_;
  Duration period_;
  TaskId recharge_;
  std::set<TaskId> discouraged_;
};

}  // namespace mba
