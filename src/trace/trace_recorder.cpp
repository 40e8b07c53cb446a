#include "trace/trace_recorder.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "trace/trace_format.hpp"

namespace mba {

TraceRecorder::TraceRecorder(TaskWorkspace& workspace, RowSink sink) : workspace_(workspace), sink_(std::move(sink)) {
  for (const Task& t : workspace.query({.open_only = true})) {
    if (workspace.types().at(t.type).in_trace) open_[t.id] = format_task(t, workspace.types(), workspace.sources());
  }
  subscription_ = workspace.subscribe(
      {.kinds = {TaskEventKind::Added, TaskEventKind::Modified, TaskEventKind::StatusChanged, TaskEventKind::Removed}},
      [this](const TaskEvent& e) { on_event(e); });
}

void TraceRecorder::on_event(const TaskEvent& event) {
  const Task& t = event.task;
  if (!workspace_.types().at(t.type).in_trace) return;
  if (event.kind == TaskEventKind::Removed || !t.is_open()) {
    open_.erase(t.id);
  } else {
    open_[t.id] = format_task(t, workspace_.types(), workspace_.sources());
  }
}

void TraceRecorder::flush(TimePoint now) {
  // A row shows the oldest open tasks and counts the rest: a run with
  // thousands of tasks open at once writes rows of a few hundred
  // characters, not of a hundred thousand, every time one changes.
  std::vector<std::string> current;
  current.reserve(std::min(open_.size(), kMostTasksInARow) + 1);
  for (const auto& [id, text] : open_) {
    if (current.size() == kMostTasksInARow) break;
    current.push_back(text);
  }
  if (open_.size() > kMostTasksInARow) current.push_back(fmt::format("... {} more", open_.size() - kMostTasksInARow));
  if (current == last_written_) return;
  last_written_ = std::move(current);
  rows_.push_back(format_trace_row(now, last_written_));
  if (sink_) sink_(rows_.back());
}

}  // namespace mba
