#include "motivations/obey.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "motivations/framework_tasks.hpp"
#include "motivations/task_queries.hpp"

namespace mba {

Obey::Obey(std::vector<UserRequest> requests, const WorldModel& world, RequestInbox* inbox, Duration period)
    : requests_(std::move(requests)), period_(period), world_(&world), inbox_(inbox) {
  std::stable_sort(requests_.begin(), requests_.end(), [](const auto& a, const auto& b) { return a.at < b.at; });
  for (const UserRequest& r : requests_) {
    // A cancellation's own id names nothing (as in scenario files).
    if (!std::holds_alternative<CancelRequest>(r.what)) used_ids_.insert(r.id);
  }
}

void Obey::tick(MotivationContext& c) {
  for (; next_ < requests_.size() && requests_[next_].at <= c.now(); ++next_) {
    const UserRequest& r = requests_[next_];
    if (const auto* t = std::get_if<TaskRequest>(&r.what)) {
      task(c, r.id, *t);
    } else if (const auto* cancellation = std::get_if<CancelRequest>(&r.what)) {
      cancel(c, *cancellation);
    }
  }
  if (inbox_ == nullptr) return;
  for (IncomingRequest& r : inbox_->take(kTakenPerTick)) inbox_->answer(answer(c, std::move(r)));
}

TaskId Obey::task(MotivationContext& c, const std::string& id, const TaskRequest& r) {
  Parameters params = r.params;
  // A recipe of several stages begins at its first.
  const app::TaskType* type = world_->application.find(r.type);
  if (type != nullptr && type->recipe.size() > 1) params.set("stage", type->recipe.front().name);
  params.set("request", id);
  if (r.priority) params.set("priority", *r.priority);
  const TaskId task = c.submit(r.type, std::move(params));
  c.recommend(task, Recommendation::Recommend);
  tasks_[id] = task;
  return task;
}

void Obey::cancel(MotivationContext& c, const CancelRequest& cancellation) {
  const auto it = tasks_.find(cancellation.id);
  if (it != tasks_.end()) finish(c.workspace(), it->second, TaskStatus::Cancelled);
}

RequestAnswer Obey::answer(MotivationContext& c, IncomingRequest r) {
  if (r.id.empty()) {
    r.id = fresh_id();
  } else if (used_ids_.contains(r.id)) {
    return {r.id, false, {}, fmt::format("request id '{}' is used already", r.id)};
  }
  if (const auto* named = std::get_if<NamedTaskRequest>(&r.what)) {
    auto read = typed(*named);
    if (auto* why = std::get_if<std::string>(&read)) return {r.id, false, {}, std::move(*why)};
    const TaskRequest& t = std::get<TaskRequest>(read);
    if (auto why = refusal(c, t)) return {r.id, false, {}, std::move(*why)};
    used_ids_.insert(r.id);
    return {r.id, true, task(c, r.id, t), {}};
  }
  if (auto why = refusal(c, r)) return {r.id, false, {}, std::move(*why)};
  used_ids_.insert(r.id);
  if (const auto* cancellation = std::get_if<CancelRequest>(&r.what)) {
    cancel(c, *cancellation);
  } else if (const auto* planner = std::get_if<PlannerRequest>(&r.what)) {
    inbox_->switch_planner(planner->on);
  }
  return {r.id, true, {}, {}};
}

std::optional<std::string> Obey::refusal(const MotivationContext& c, const IncomingRequest& r) const {
  if (const auto* cancellation = std::get_if<CancelRequest>(&r.what)) {
    const auto it = tasks_.find(cancellation->id);
    if (it == tasks_.end()) return fmt::format("cancel: no request has the id '{}'", cancellation->id);
    const auto task = c.workspace().find(it->second);
    if (!task || is_terminal(task->status))
      return fmt::format("cancel: request '{}' is done with ({})", cancellation->id,
                         task ? to_string(task->status) : std::string_view{"removed"});
  }
  return std::nullopt;
}

std::optional<std::string> Obey::refusal(const MotivationContext& c, const TaskRequest& r) const {
  const app::TaskType* type = world_->application.find(r.type);
  if (type == nullptr) {
    std::string known;
    for (const auto& t : world_->application.types)
      known += fmt::format("{}{}", known.empty() ? "" : ", ", t.info.name);
    return fmt::format("unknown task type '{}' (the application {} has: {})", r.type, world_->application.name, known);
  }
  if (auto why = c.workspace().types().check(r.type, r.params)) return why;
  std::string name = r.type;
  std::ranges::transform(name, name.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  for (const auto& [param, value] : r.params) {
    if (const auto* w = std::get_if<WaypointRef>(&value)) {
      if (auto why = unknown_place(w->name)) return why;
    }
    if (const auto* d = std::get_if<Duration>(&value); d != nullptr && *d <= Duration::zero())
      return fmt::format("{} {}: expected a positive number of seconds", name, param);
  }
  if (type->period) {
    const auto* start = r.params.get<TimePoint>(type->period->start);
    if (start != nullptr && *start < c.now())
      return fmt::format("{} {} {} is before now ({})", name, type->period->start, format_mm_ss(*start),
                         format_mm_ss(c.now()));
  }
  return std::nullopt;
}

std::variant<TaskRequest, std::string> Obey::typed(const NamedTaskRequest& r) const {
  TaskRequest out{r.type, {}, r.priority};
  const app::TaskType* type = world_->application.find(r.type);
  if (type == nullptr) return out;  // refusal() names the known types
  for (const auto& [name, text] : r.params) {
    const auto spec = std::ranges::find(type->info.params, name, &ParamSpec::name);
    if (spec == type->info.params.end() || name == "stage" || name == "request" || name == "priority") {
      std::string known;
      for (const auto& p : type->info.params)
        if (p.name != "stage" && p.name != "request" && p.name != "priority")
          known += fmt::format("{}{}", known.empty() ? "" : ", ", p.name);
      return fmt::format("{}: no parameter '{}' (its parameters: {})", r.type, name, known);
    }
    const auto value = parse_value(spec->kind, text);
    if (!value) return fmt::format("{} {}: expected {}, got '{}'", r.type, name, expected_text(spec->kind), text);
    out.params.set(name, *value);
  }
  return out;
}

std::optional<std::string> Obey::unknown_place(const std::string& name) const {
  if (world_->position_of(name)) return std::nullopt;
  std::string known;
  for (const auto& w : world_->places.waypoints) known += fmt::format("{}, ", w.name);
  return fmt::format("unknown waypoint '{}' (known: {}{})", name, known, tasks::kDock);
}

std::string Obey::fresh_id() {
  for (;;) {
    std::string id = fmt::format("net-{}", ++made_ids_);
    if (!used_ids_.contains(id)) return id;
  }
}

}  // namespace mba
