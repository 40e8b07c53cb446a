#pragma once

#include <nlohmann/json.hpp>
#include <ostream>

#include "core/decision_observer.hpp"
#include "core/task_workspace.hpp"

namespace mba {

// The JSON Lines log of a run: every DTW event, and every change of
// selection, activation and exploitation, stamped with mission time. Each
// line is flushed when written, so a crash loses at most the line being
// written. docs/EVENT_LOG.md describes the fields.
class EventLog final : public DecisionObserver {
 public:
  EventLog(TaskWorkspace& workspace, std::ostream& out);

  void on_selection(TimePoint now, std::span<const TaskId> selected, std::span<const TaskId> deselected) override;
  void on_activation(TimePoint now, std::string_view behavior, TaskId task, bool active) override;
  void on_exploitation(TimePoint now, std::string_view behavior, bool exploited) override;
  // Anything else a run wants on record (a request, the planner's answer).
  void write(TimePoint now, std::string_view event, nlohmann::json fields);

 private:
  void on_task_event(const TaskEvent& event);
  void write_line(nlohmann::json line);

  const TaskWorkspace& workspace_;
  std::ostream& out_;
  Subscription subscription_;
};

[[nodiscard]] nlohmann::json to_json(const Parameters& params);

}  // namespace mba
