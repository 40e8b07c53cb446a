#include "motivations/rest.hpp"

#include "motivations/paper_tasks.hpp"
#include "motivations/task_queries.hpp"

namespace mba {

RestMotivation::RestMotivation(const WorldModel& world, const PluginConfig& c)
    : world_(world),
      message_time_(seconds(c.value("message_seconds", 5.0))),
      full_battery_(c.value("full_battery", 0.95)),
      period_(seconds(c.value("period", 0.2))) {}

bool RestMotivation::stay_done(MotivationContext& c, const Task& task, TimePoint since) {
  if (task.type == tasks::kGuard) {
    return c.now() >= *task.params.get<TimePoint>("start") + *task.params.get<Duration>("duration");
  }
  if (task.type == tasks::kRecharge) return c.percepts().battery >= full_battery_;
  return c.now() - since >= message_time_;
}

void RestMotivation::end_stay(MotivationContext& c, TaskId task, TaskStatus rest_status) {
  const auto it = stays_.find(task);
  if (it == stays_.end()) return;
  finish(c.workspace(), it->second.rest, rest_status);
  stays_.erase(it);
}

void RestMotivation::complete(MotivationContext& c, const Task& task) {
  end_stay(c, task.id, TaskStatus::Succeeded);
  if (task.type == tasks::kDeliver) {
    const auto* stage = task.params.get<std::string>("stage");
    if (stage == nullptr || *stage == tasks::kStageGet) {
      Parameters next = task.params;
      next.set("stage", std::string{tasks::kStageGive});
      c.workspace().modify(task.id, std::move(next));
      return;
    }
  }
  finish(c.workspace(), task.id, TaskStatus::Succeeded);
}

void RestMotivation::tick(MotivationContext& c) {
  TaskWorkspace& dtw = c.workspace();
  // Stays for tasks that have ended another way end too.
  for (auto it = stays_.begin(); it != stays_.end();) {
    const auto task = dtw.find(it->first);
    if (task && task->is_open()) {
      ++it;
      continue;
    }
    finish(dtw, it->second.rest, TaskStatus::Cancelled);
    it = stays_.erase(it);
  }
  const bool recharging = !open_tasks(dtw, tasks::kRecharge).empty();
  const Vec2 robot = c.percepts().pose().position;
  for (std::string_view type : {tasks::kRecharge, tasks::kGuard, tasks::kDeliver}) {
    for (const Task& task : open_tasks(dtw, type)) {
      if (recharging && type != tasks::kRecharge) {
        end_stay(c, task.id, TaskStatus::Cancelled);  // charging first
        continue;
      }
      if (type == tasks::kGuard &&
          c.now() >= *task.params.get<TimePoint>("start") + *task.params.get<Duration>("duration") &&
          !stays_.contains(task.id)) {
        finish(dtw, task.id, TaskStatus::Failed);  // its period passed without the robot there
        continue;
      }
      const auto place = next_location(task);
      const auto stay = stays_.find(task.id);
      if (stay == stays_.end()) {
        // Stays at the place the robot is at run side by side: two Guards
        // whose periods overlap, or a message given while a Guard waits
        // to begin, are each kept by the robot standing there.
        if (!place || !world_.is_at(*place, robot)) continue;
        const TaskId rest = c.submit(std::string{tasks::kRest}, {{"area", WaypointRef{*place}}}, task.id);
        c.recommend(rest, Recommendation::Recommend);
        stays_[task.id] = {rest, c.now()};
        if (task.status == TaskStatus::Pending) dtw.set_status(task.id, TaskStatus::Active);
        continue;
      }
      // Waiting for a Guard to begin, the robot may be sent elsewhere first
      // (the planner does so): the stay ends, and starts again on return.
      if (type == tasks::kGuard && c.now() < *task.params.get<TimePoint>("start") && place &&
          !world_.is_at(*place, robot)) {
        end_stay(c, task.id, TaskStatus::Cancelled);
        continue;
      }
      if (stay_done(c, task, stay->second.since)) complete(c, task);
    }
  }
}

}  // namespace mba
