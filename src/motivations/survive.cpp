#include "motivations/survive.hpp"

#include "motivations/framework_tasks.hpp"
#include "motivations/task_queries.hpp"

namespace mba {

Survive::Survive(const PluginConfig& c)
    : low_battery_(c.value("low_battery", 0.25)), period_(seconds(c.value("period", 0.5))) {}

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
  if (!charging && c.percepts().battery < low_battery_) {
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
