#include "scenario/standstill_watch.hpp"

#include "motivations/framework_tasks.hpp"

namespace mba {

StandstillWatch::StandstillWatch(const TaskWorkspace& workspace, const WorldModel& world, double radius)
    : workspace_(workspace), world_(world), radius_(radius) {}

bool StandstillWatch::idle_with_work(Vec2 robot) const {
  bool work = false;
  for (const Task& task : workspace_.query({.open_only = true})) {
    // Charging at the dock as the plan says (a Rest of the Plan's own, with
    // no task above it) is work too.
    if (task.type == tasks::kRest && !task.parent) {
      const auto* area = task.params.get<WaypointRef>("area");
      if (area != nullptr && world_.is_near(area->name, robot)) return false;
    }
    if (!world_.is_high_level(task.type)) continue;
    work = true;
    const auto place = world_.next_location(task);
    if (place && world_.is_near(*place, robot)) return false;
  }
  return work;
}

void StandstillWatch::check(TimePoint now, Vec2 robot) {
  if (!idle_with_work(robot)) {
    since_.reset();
    return;
  }
  if (!since_ || distance(anchor_, robot) > radius_) {
    since_ = now;  // moved off (or a new stand): it begins here
    anchor_ = robot;
    return;
  }
  if (now - *since_ > longest_) {
    longest_ = now - *since_;
    longest_began_ = since_;
  }
}

}  // namespace mba
