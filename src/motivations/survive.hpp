#pragma once

#include <memory>
#include <optional>
#include <set>

#include "core/motivation.hpp"
#include "core/settings.hpp"
#include "motivations/drain_estimate.hpp"
#include "motivations/world_model.hpp"
#include "nav/distances_to_places.hpp"

namespace mba {

// Survive (instinctual): the robot's physical integrity. It always
// recommends Avoid; when the battery runs low it adds a Recharge task and,
// until it is done, discourages every other stay and journey, so that
// charging preempts everything else.
//
// Low means below `low_battery`, or below what the way to the dock takes
// from where the robot is, whichever is more: the path planner's distance
// to the dock times the drain per metre the robot has measured, times
// 1 + `dock_margin`, plus `dock_reserve` left on arrival. So the robot far
// from the dock turns back sooner than near it, and never runs flat on
// the way. Until it has driven enough to measure its drain, the floor alone
// counts.
//
// Settings: low_battery (0.25), dock_margin (0.5), dock_reserve (0.05),
// period (0.5 s).
class Survive final : public Motivation {
 public:
  // Without a world (tests of the rule alone), the floor alone counts.
  explicit Survive(Settings& settings, const WorldModel* world = nullptr);
  ~Survive() override;
  SourceKind kind() const override { return SourceKind::Instinctual; }
  Duration period() const override { return period_; }
  void start(MotivationContext& context) override;
  void tick(MotivationContext& context) override;

  // The charge the robot needs to reach the dock from `robot`, margin and
  // reserve included; nothing while the drain is not measured yet or no
  // path leads there.
  [[nodiscard]] std::optional<double> needed_to_dock(Vec2 robot);

 private:
  [[nodiscard]] bool low(const MotivationContext& c);

  const WorldModel* world_;
  double low_battery_;
  double dock_margin_;
  double dock_reserve_;
  Duration period_;
  DrainEstimate drain_;
  // The path distances to the dock, swept the first time they are needed.
  std::unique_ptr<nav::DistancesToPlaces> to_dock_;
  TaskId recharge_;
  std::set<TaskId> discouraged_;
};

}  // namespace mba
