#include "motivations/rest.hpp"

#include "application/recipe.hpp"
#include "motivations/framework_tasks.hpp"
#include "motivations/task_queries.hpp"

namespace mba {

app::StayWindow RestMotivation::stay_times(const Task& task) const {
  const app::TaskType* type = world_.type_of(task);
  return type != nullptr ? app::stay_window(*type, task) : app::StayWindow{};
}

Duration RestMotivation::stay_seconds(const app::Stage& stage) const {
  return seconds(stage.stay.seconds.evaluate([&](std::string_view name) -> std::optional<double> {
    const auto it = constants_.find(name);
    return it != constants_.end() ? std::optional{it->second} : std::nullopt;
  }));
}

RestMotivation::RestMotivation(const WorldModel& world, Settings& s)
    : world_(world),
      constants_(app::constants_with(world.application, s)),
      full_battery_(s.number("full_battery", 0.95, {0, 1}, "a charge ends at this battery")),
      period_(seconds(s.number("period", 0.2, {0.01, 3600}, "seconds between its ticks"))) {}

const app::Stage* RestMotivation::stage_of(const Task& task) const {
  const app::TaskType* type = world_.type_of(task);
  return type != nullptr ? app::current_stage(*type, task) : nullptr;
}

bool RestMotivation::stay_done(MotivationContext& c, const Task& task, TimePoint since) {
  if (task.type == tasks::kRecharge) return c.percepts().battery >= full_battery_;
  const app::Stage* stage = stage_of(task);
  if (stage == nullptr) return true;
  const app::StayWindow times = stay_times(task);
  switch (stage->stay.kind) {
    case app::StayRule::Kind::Period: return c.now() >= times.closes.value_or(c.now());
    case app::StayRule::Kind::Seconds: break;
  }
  // A wait for the window to open does not count.
  return c.now() - std::max(since, times.opens.value_or(since)) >= stay_seconds(*stage);
}

std::optional<TimePoint> RestMotivation::latest_start(const Task& task) const {
  const app::Stage* stage = stage_of(task);
  const auto closes = stay_times(task).closes;
  if (stage == nullptr || !closes) return std::nullopt;
  if (stage->stay.kind == app::StayRule::Kind::Period) return closes;
  return *closes - stay_seconds(*stage);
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
      const app::StayWindow times = stay_times(task);
      const auto stay = stays_.find(task.id);
      const auto latest = latest_start(task);
      // Its period passed without the robot there, or its desk closes
      // before a stay begun now could be over. A stay begun in time ends in time.
      if (stay == stays_.end() && latest && c.now() >= *latest) {
        finish(dtw, task.id, TaskStatus::Failed);
        continue;
      }
      // A task the sources do not select (the planner set it aside) is not
      // stayed for: the robot goes where the plan says.
      if (!is_desired(dtw, task.id)) {
        end_stay(c, task.id, TaskStatus::Cancelled);
        continue;
      }
      const auto place = world_.next_location(task);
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
      // Waiting for a period or a window to begin, the robot may be sent
      // elsewhere first (the planner does so): the stay ends, and starts
      // again on return.
      if (times.opens && c.now() < *times.opens && place && !world_.is_at(*place, robot)) {
        end_stay(c, task.id, TaskStatus::Cancelled);
        continue;
      }
      if (stay_done(c, task, stay->second.since)) complete(c, task);
    }
  }
}

}  // namespace mba
