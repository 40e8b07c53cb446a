#pragma once

#include "core/motivation.hpp"
#include "core/settings.hpp"

namespace mba {

// Explore (instinctual): motivates the robot to discover its environment.
// It keeps an Explore and a Localize task, and a Wander task only while
// there is nothing else to do (no journey under way), as in the paper's
// traces where W comes and goes.
//
// Settings: localize (true), period (0.5 s).
class Explore final : public Motivation {
 public:
  explicit Explore(Settings& settings);
  SourceKind kind() const override { return SourceKind::Instinctual; }
  Duration period() const override { return period_; }
  void start(MotivationContext& context) override;
  void tick(MotivationContext& context) override;

 private:
  bool localize_;
  Duration period_;
  TaskId wander_;
};

}  // namespace mba
