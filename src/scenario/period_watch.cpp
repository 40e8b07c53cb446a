#include "scenario/period_watch.hpp"

namespace mba {

void PeriodWatch::check(TimePoint now, Vec2 robot) {
  for (const app::TaskType& type : world_.application.types) {
    if (!type.period) continue;
    for (const Task& g : workspace_.query({.type = type.info.name})) {
      const TimePoint start = *g.params.get<TimePoint>(type.period->start);
      const TimePoint end = start + *g.params.get<Duration>(type.period->duration);
      if (now < start || now > end) continue;
      const auto place = world_.next_location(g);
      // At the place, with slack for a robot jostled by Avoid.
      const bool there = place && world_.is_near(*place, robot);
      auto& verdict = verdicts_[g.id];
      verdict = verdict.value_or(true) && there;
    }
  }
}

bool PeriodWatch::on_time(TaskId task) const {
  const auto it = verdicts_.find(task);
  return it != verdicts_.end() && it->second.value_or(false);
}

}  // namespace mba
