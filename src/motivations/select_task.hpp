#pragma once

#include "core/motivation.hpp"
#include "core/settings.hpp"
#include "motivations/world_model.hpp"

namespace mba {

// Select Task (instinctual): when no rational source has prioritized a
// journey, picks the high-level task whose next location is physically
// closest (straight-line distance, walls notwithstanding, which is what gives
// the paper's Table 1 its oscillations) and submits a ProceedTo there; after
// turning back three times to the place it last gave up on, it keeps to
// that journey, so that a corridor leading away first cannot hold it for
// ever. A
// Recharge comes before anything else. Time constraints are not its
// business: that is what the planner adds. A task the sources do not select
// (one the planner set aside, which it discourages) is not pursued.
//
// Settings: period (1 s).
class SelectTask final : public Motivation {
 public:
  SelectTask(const WorldModel& world, Settings& settings);
  SourceKind kind() const override { return SourceKind::Instinctual; }
  Duration period() const override { return period_; }
  void tick(MotivationContext& context) override;

 private:
  [[nodiscard]] bool rational_journey_under_way(const MotivationContext& c) const;
  void withdraw(MotivationContext& c);

  // Turns back to the place it last gave up going to, after which it keeps
  // to its journey until there.
  static constexpr int kTurnsBack = 3;

  const WorldModel& world_;
  Duration period_;
  TaskId proceed_;      // the ProceedTo it submitted, while open
  std::string left_;    // the place it last gave up going to, on this journey
  int turns_back_ = 0;  // times it went back to it
};

}  // namespace mba
