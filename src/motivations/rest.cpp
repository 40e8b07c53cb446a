#include "motivations/rest.hpp"

#include "application/recipe.hpp"
#include "motivations/framework_tasks.hpp"
#include "motivations/task_queries.hpp"

namespace mba {
namespace {

// The time a task's period ends; nothing for a task without one.
std::optional<TimePoint> period_end(const app::TaskType* type, const Task& task) {
  if (type == nullptr || !type->period) return std::nullopt;
  const auto* start = task.params.get<TimePoint>(type->period->start);
  const auto* duration = task.params.get<Duration>(type->period->duration);
  if (start == nullptr || duration == nullptr) return std::nullopt;
  return *start + *duration;
}

std::optional<TimePoint> period_start(const app::TaskType* type, const Task& task) {
  if (type == nullptr || !type->period) return std::nullopt;
  const auto* start = task.params.get<TimePoint>(type->period->start);
  return start != nullptr ? std::optional{*start} : std::nullopt;
}

}  // namespace

RestMotivation::RestMotivation(const WorldModel& world, const PluginConfig& c)
    : world_(world),
      constants_(app::constants_with(world.application, c)),
      full_battery_(c.value("full_battery", 0.95)),
      period_(seconds(c.value("period", 0.2))) {}

const app::Stage* RestMotivation::stage_of(const Task& task) const {
  const app::TaskType* type = world_.type_of(task);
  return type != nullptr ? app::current_stage(*type, task) : nullptr;
}

bool RestMotivation::stay_done(MotivationContext& c, const Task& task, TimePoint since) {
  if (task.type == tasks::kRecharge) return c.percepts().battery >= full_battery_;
  const app::Stage* stage = stage_of(task);
  if (stage == nullptr) return true;
  switch (stage->stay.kind) {
    case app::StayRule::Kind::Period: return c.now() >= period_end(world_.type_of(task), task).value_or(c.now());
    case app::StayRule::Kind::Seconds: break;
  }
  const double wait = stage->stay.seconds.evaluate([&](std::string_view name) -> std::optional<double> {
    const auto it = constants_.find(name);
    return it != constants_.end() ? std::optional{it->second} : std::nullopt;
  });
  return c.now() - since >= seconds(wait);
}

void RestMotivation::end_stay(MotivationContext& c, TaskId task, TaskStatus rest_status) {
  const auto it = stays_.find(task);
  if (it == stays_.end()) return;
  finish(c.workspace(), it->second.rest, rest_status);
  stays_.erase(it);
}

void RestMotivation::complete(MotivationContext& c, const Task& task) {
  end_stay(c, task.id, TaskStatus::Succeeded);
  // On to the recipe's next stage, if it has one.
  const app::TaskType* type = world_.type_of(task);
  const app::Stage* stage = stage_of(task);
  if (type != nullptr && stage != nullptr) {
    const std::size_t next = app::stage_index(*type, *stage) + 1;
    if (next < type->recipe.size()) {
      Parameters params = task.params;
      params.set("stage", type->recipe[next].name);
      c.workspace().modify(task.id, std::move(params));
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
  std::vector<std::string> types{std::string{tasks::kRecharge}};
  for (const app::TaskType& t : world_.application.types) types.push_back(t.info.name);
  for (const std::string& type_name : types) {
    for (const Task& task : open_tasks(dtw, type_name)) {
      if (recharging && type_name != tasks::kRecharge) {
        end_stay(c, task.id, TaskStatus::Cancelled);  // charging first
        continue;
      }
      const app::TaskType* type = world_.type_of(task);
      const app::Stage* stage = stage_of(task);
      const bool in_period = stage != nullptr && stage->stay.kind == app::StayRule::Kind::Period;
      if (in_period && c.now() >= period_end(type, task).value_or(TimePoint::max()) && !stays_.contains(task.id)) {
        finish(dtw, task.id, TaskStatus::Failed);  // its period passed without the robot there
        continue;
      }
      const auto place = world_.next_location(task);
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
      // Waiting for a period to begin, the robot may be sent elsewhere first
      // (the planner does so): the stay ends, and starts again on return.
      if (in_period && c.now() < period_start(type, task).value_or(TimePoint::min()) && place &&
          !world_.is_at(*place, robot)) {
        end_stay(c, task.id, TaskStatus::Cancelled);
        continue;
      }
      if (stay_done(c, task, stay->second.since)) complete(c, task);
    }
  }
}

}  // namespace mba
