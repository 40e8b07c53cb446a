#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "application/application.hpp"
#include "core/task_workspace.hpp"

namespace mba {

// What became of each requested task, for the run's summary: when it was
// requested, when work on it started (it or a task under it became active),
// when it ended and how, and, for a Guard, whether it was on time.
class TaskLedger {
 public:
  struct Entry {
    std::string request;
    TaskId task;
    std::string type;
    nlohmann::json params;
    TimePoint requested;
    std::optional<TimePoint> started;
    std::optional<TimePoint> ended;
    TaskStatus status = TaskStatus::Pending;
    std::optional<bool> on_time;  // nothing for tasks without a time constraint
    bool deadline = false;        // its type must be done by a time (TaskType::has_deadline)
  };

  // `application`: whose task types say which tasks have a deadline.
  TaskLedger(TaskWorkspace& workspace, const app::Application& application);

  [[nodiscard]] const std::vector<Entry>& entries() const { return entries_; }
  [[nodiscard]] bool all_done() const;
  // A Guard's verdict, from watching the robot: at the area by the start and
  // there for the whole period.
  void set_on_time(TaskId task, bool on_time);

  [[nodiscard]] nlohmann::json to_json() const;

 private:
  void on_event(const TaskEvent& event);
  Entry* find(TaskId task);

  const app::Application& application_;
  std::vector<Entry> entries_;
  Subscription subscription_;
};

}  // namespace mba
