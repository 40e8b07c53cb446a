#include "motivations/obey.hpp"

#include <algorithm>

#include "motivations/paper_tasks.hpp"
#include "motivations/task_queries.hpp"

namespace mba {

Obey::Obey(std::vector<UserRequest> requests, Duration period) : requests_(std::move(requests)), period_(period) {
  std::stable_sort(requests_.begin(), requests_.end(), [](const auto& a, const auto& b) { return a.at < b.at; });
}

void Obey::tick(MotivationContext& c) {
  for (; next_ < requests_.size() && requests_[next_].at <= c.now(); ++next_) {
    const UserRequest& r = requests_[next_];
    if (const auto* guard = std::get_if<GuardRequest>(&r.what)) {
      Parameters params{{"area", WaypointRef{guard->area}},
                        {"start", guard->start},
                        {"duration", guard->duration},
                        {"request", r.id}};
      if (guard->priority) params.set("priority", *guard->priority);
      const TaskId id = c.submit(std::string{tasks::kGuard}, std::move(params));
      c.recommend(id, Recommendation::Recommend);
      tasks_[r.id] = id;
    } else if (const auto* deliver = std::get_if<DeliverRequest>(&r.what)) {
      Parameters params{{"from", WaypointRef{deliver->from}},
                        {"to", WaypointRef{deliver->to}},
                        {"stage", std::string{tasks::kStageGet}},
                        {"request", r.id}};
      if (deliver->priority) params.set("priority", *deliver->priority);
      const TaskId id = c.submit(std::string{tasks::kDeliver}, std::move(params));
      c.recommend(id, Recommendation::Recommend);
      tasks_[r.id] = id;
    } else if (const auto* cancel = std::get_if<CancelRequest>(&r.what)) {
      const auto it = tasks_.find(cancel->id);
      if (it != tasks_.end()) finish(c.workspace(), it->second, TaskStatus::Cancelled);
    }
  }
}

}  // namespace mba
