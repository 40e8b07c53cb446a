#include "motivations/survive.hpp"

#include "motivations/framework_tasks.hpp"
#include "motivations/task_queries.hpp"

namespace mba {

Survive::Survive(Settings& s, const WorldModel* world)
    : world_(world),
      low_battery_(s.number("low_battery", 0.25, {0, 1}, "a Recharge below this battery, wherever the robot is")),
      dock_margin_(s.number("dock_margin", 0.5, {0, 10}, "the way to the dock's drain is counted 1 + this times")),
      dock_reserve_(s.number("dock_reserve", 0.05, {0, 1}, "battery left on arrival at the dock")),
      period_(seconds(s.number("period", 0.5, {0.01, 3600}, "seconds between its ticks"))) {}

Survive::~Survive() = default;

std::optional<double> Survive::needed_to_dock(Vec2 robot) {
  const auto per_metre = drain_.per_metre();
  if (world_ == nullptr || !per_metre) return std::nullopt;
  if (!to_dock_)
    to_dock_ = std::make_unique<nav::DistancesToPlaces>(world_->sweeps, std::vector{world_->places.dock_place()});
  const auto metres = to_dock_->from(robot).front();
  if (!metres) return std::nullopt;
  return *metres * *per_metre * (1.0 + dock_margin_) + dock_reserve_;
}

bool Survive::low(const MotivationContext& c) {
  const double battery = c.percepts().battery;
  if (battery < low_battery_) return true;
  // The sweep to the dock is made only once the battery is down to where
  // the trip could matter: most runs never need it.
  constexpr double kWorthLooking = 0.6;
  if (battery > kWorthLooking) return false;
  const auto needed = needed_to_dock(c.percepts().pose().position);
  return needed && battery < *needed;
}

void Survive::start(MotivationContext& c) {
  c.recommend(c.submit(std::string{tasks::kAvoid}), Recommendation::Recommend);
}

void Survive::tick(MotivationContext& c) {
  TaskWorkspace& dtw = c.workspace();
  const auto recharge = recharge_ ? dtw.find(recharge_) : std::nullopt;
  const bool charging = recharge && recharge->is_open();
  if (!charging && !discouraged_.empty()) {
    for (TaskId t : discouraged_) {
      if (dtw.find(t)) dtw.recommend(c.self(), t, Recommendation::Neutral);
    }
    discouraged_.clear();
  }
  drain_.update(to_seconds(c.now()), c.percepts().battery, c.percepts().pose().position);
  if (!charging && low(c)) {
    recharge_ = c.submit(std::string{tasks::kRecharge});
    c.recommend(recharge_, Recommendation::Recommend);
  }
  if (!recharge_ || !dtw.find(recharge_) || !dtw.find(recharge_)->is_open()) return;
  for (std::string_view type : {tasks::kProceedTo, tasks::kRest}) {
    for (const Task& t : open_tasks(dtw, type)) {
      if (t.parent == recharge_) continue;
      c.recommend(t.id, Recommendation::Discourage);
      discouraged_.insert(t.id);
    }
  }
}

}  // namespace mba
