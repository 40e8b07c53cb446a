#include "motivations/obey.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "motivations/paper_tasks.hpp"
#include "motivations/task_queries.hpp"

namespace mba {

Obey::Obey(std::vector<UserRequest> requests, Duration period) : requests_(std::move(requests)), period_(period) {
  std::stable_sort(requests_.begin(), requests_.end(), [](const auto& a, const auto& b) { return a.at < b.at; });
  for (const UserRequest& r : requests_) {
    // A cancellation's own id names nothing (as in scenario files).
    if (!std::holds_alternative<CancelRequest>(r.what)) used_ids_.insert(r.id);
  }
}

Obey::Obey(std::vector<UserRequest> requests, const WorldModel& world, RequestInbox& inbox, Duration period)
    : Obey(std::move(requests), period) {
  world_ = &world;
  inbox_ = &inbox;
}

void Obey::tick(MotivationContext& c) {
  for (; next_ < requests_.size() && requests_[next_].at <= c.now(); ++next_) {
    const UserRequest& r = requests_[next_];
    if (const auto* g = std::get_if<GuardRequest>(&r.what)) {
      guard(c, r.id, *g);
    } else if (const auto* d = std::get_if<DeliverRequest>(&r.what)) {
      deliver(c, r.id, *d);
    } else if (const auto* cancellation = std::get_if<CancelRequest>(&r.what)) {
      cancel(c, *cancellation);
    }
  }
  if (inbox_ == nullptr) return;
  for (IncomingRequest& r : inbox_->take(kTakenPerTick)) inbox_->answer(answer(c, std::move(r)));
}

TaskId Obey::guard(MotivationContext& c, const std::string& id, const GuardRequest& g) {
  Parameters params{{"area", WaypointRef{g.area}}, {"start", g.start}, {"duration", g.duration}, {"request", id}};
  if (g.priority) params.set("priority", *g.priority);
  const TaskId task = c.submit(std::string{tasks::kGuard}, std::move(params));
  c.recommend(task, Recommendation::Recommend);
  tasks_[id] = task;
  return task;
}

TaskId Obey::deliver(MotivationContext& c, const std::string& id, const DeliverRequest& d) {
  Parameters params{{"from", WaypointRef{d.from}},
                    {"to", WaypointRef{d.to}},
                    {"stage", std::string{tasks::kStageGet}},
                    {"request", id}};
  if (d.priority) params.set("priority", *d.priority);
  const TaskId task = c.submit(std::string{tasks::kDeliver}, std::move(params));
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
  if (auto why = refusal(c, r)) return {r.id, false, {}, std::move(*why)};
  used_ids_.insert(r.id);
  TaskId task;
  if (const auto* g = std::get_if<GuardRequest>(&r.what)) {
    task = guard(c, r.id, *g);
  } else if (const auto* d = std::get_if<DeliverRequest>(&r.what)) {
    task = deliver(c, r.id, *d);
  } else if (const auto* cancellation = std::get_if<CancelRequest>(&r.what)) {
    cancel(c, *cancellation);
  } else if (const auto* planner = std::get_if<PlannerRequest>(&r.what)) {
    inbox_->switch_planner(planner->on);
  }
  return {r.id, true, task, {}};
}

std::optional<std::string> Obey::refusal(const MotivationContext& c, const IncomingRequest& r) const {
  if (const auto* g = std::get_if<GuardRequest>(&r.what)) {
    if (auto why = unknown_place(g->area)) return why;
    if (g->start < c.now())
      return fmt::format("guard start {} is before now ({})", format_mm_ss(g->start), format_mm_ss(c.now()));
    if (g->duration <= Duration::zero()) return std::string{"guard duration: expected a positive number of seconds"};
  } else if (const auto* d = std::get_if<DeliverRequest>(&r.what)) {
    if (auto why = unknown_place(d->from)) return why;
    if (auto why = unknown_place(d->to)) return why;
  } else if (const auto* cancellation = std::get_if<CancelRequest>(&r.what)) {
    const auto it = tasks_.find(cancellation->id);
    if (it == tasks_.end()) return fmt::format("cancel: no request has the id '{}'", cancellation->id);
    const auto task = c.workspace().find(it->second);
    if (!task || is_terminal(task->status))
      return fmt::format("cancel: request '{}' is done with ({})", cancellation->id,
                         task ? to_string(task->status) : std::string_view{"removed"});
  }
  return std::nullopt;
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
