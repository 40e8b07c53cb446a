#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/task_workspace.hpp"

namespace mba {

// Writes the paper's trace table: a row whenever the set of open tasks in the
// DTW has changed (tasks of types marked not `in_trace` left out). Changes are gathered as events arrive and a row is
// written at flush(), which the scheduler calls after each module's tick, so that a module replacing one task by
// another in a single tick gives one row.
class TraceRecorder {
 public:
  using RowSink = std::function<void(const std::string& row)>;
  // A row lists at most this many open tasks, oldest first, then "... N more".
  static constexpr std::size_t kMostTasksInARow = 32;

  TraceRecorder(TaskWorkspace& workspace, RowSink sink);

  // Writes a row if the set differs from the last row written.
  void flush(TimePoint now);
  [[nodiscard]] const std::vector<std::string>& rows() const { return rows_; }

 private:
  void on_event(const TaskEvent& event);

  const TaskWorkspace& workspace_;
  RowSink sink_;
  std::map<TaskId, std::string> open_;     // in id order, as the paper lists them
  std::vector<std::string> last_written_;  // starts empty: no row until there is a task
  std::vector<std::string> rows_;
  Subscription subscription_;
};

}  // namespace mba
