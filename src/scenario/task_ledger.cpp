#include "scenario/task_ledger.hpp"

#include <algorithm>

#include "trace/event_log.hpp"

namespace mba {

TaskLedger::TaskLedger(TaskWorkspace& workspace, const app::Application& application) : application_(application) {
  subscription_ = workspace.subscribe({}, [this](const TaskEvent& e) { on_event(e); });
}

TaskLedger::Entry* TaskLedger::find(TaskId task) {
  const auto it = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.task == task; });
  return it == entries_.end() ? nullptr : &*it;
}

void TaskLedger::on_event(const TaskEvent& e) {
  if (e.kind == TaskEventKind::Added) {
    if (const auto* request = e.task.params.get<std::string>("request")) {
      Entry entry;
      entry.request = *request;
      entry.task = e.task.id;
      entry.type = e.task.type;
      const app::TaskType* type = application_.find(e.task.type);
      entry.deadline = type != nullptr && type->has_deadline();
      entry.params = mba::to_json(e.task.params);
      entry.params.erase("request");
      entry.params.erase("stage");
      entry.requested = e.time;
      entries_.push_back(std::move(entry));
    }
    return;
  }
  if (e.kind != TaskEventKind::StatusChanged) return;
  // Work on a request starts when it, or anything under it, becomes active.
  std::vector<TaskId> line = e.ancestors;
  line.push_back(e.task.id);
  for (TaskId id : line) {
    Entry* entry = find(id);
    if (entry == nullptr) continue;
    if (e.task.status == TaskStatus::Active && !entry->started) entry->started = e.time;
    if (id == e.task.id) {
      entry->status = e.task.status;
      if (is_terminal(e.task.status)) entry->ended = e.time;
    }
  }
}

bool TaskLedger::all_done() const {
  return std::all_of(entries_.begin(), entries_.end(), [](const Entry& e) { return is_terminal(e.status); });
}

void TaskLedger::set_on_time(TaskId task, bool on_time) {
  if (Entry* e = find(task)) e->on_time = on_time;
}

nlohmann::json TaskLedger::to_json() const {
  auto list = nlohmann::json::array();
  const auto status_name = [](TaskStatus s) -> std::string {
    switch (s) {
      case TaskStatus::Succeeded: return "completed";
      case TaskStatus::Failed: return "failed";
      case TaskStatus::Cancelled: return "cancelled";
      default: return "pending";
    }
  };
  const auto seconds_or_null = [](const std::optional<TimePoint>& t) {
    return t ? nlohmann::json(to_seconds(*t)) : nlohmann::json(nullptr);
  };
  for (const Entry& e : entries_) {
    list.push_back({{"id", e.request},
                    {"type", e.type},
                    {"params", e.params},
                    {"requested_at_s", to_seconds(e.requested)},
                    {"status", status_name(e.status)},
                    {"started_at_s", seconds_or_null(e.started)},
                    {"completed_at_s", seconds_or_null(e.ended)},
                    {"on_time", e.on_time ? nlohmann::json(*e.on_time) : nlohmann::json(nullptr)},
                    {"deadline", e.deadline}});
  }
  return list;
}

}  // namespace mba
