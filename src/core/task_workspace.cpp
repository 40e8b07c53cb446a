#include "core/task_workspace.hpp"

#include <fmt/format.h>
#include <algorithm>

namespace mba {

namespace {

std::string describe(const Task& task) { return fmt::format("task {} ({})", task.id.value, task.type); }

}  // namespace

TaskWorkspace::TaskWorkspace(const TaskTypeRegistry& types, const SourceRegistry& sources, const Clock& clock)
    : types_(types), sources_(sources), clock_(clock) {}

TaskWorkspace::~TaskWorkspace() = default;

TaskWorkspace::Node& TaskWorkspace::node_locked(TaskId id) {
  const auto it = index_.find(id.value);
  if (it == index_.end()) throw TaskError(fmt::format("no task {} in the workspace", id.value));
  return *it->second;
}

const TaskWorkspace::Node& TaskWorkspace::node_locked(TaskId id) const {
  const auto it = index_.find(id.value);
  if (it == index_.end()) throw TaskError(fmt::format("no task {} in the workspace", id.value));
  return *it->second;
}

void TaskWorkspace::check_source_locked(SourceId source) const {
  if (source.index >= sources_.size()) throw TaskError(fmt::format("unknown source index {}", source.index));
}

std::vector<TaskId> TaskWorkspace::ancestors_locked(TaskId id) const {
  std::vector<TaskId> ancestors;
  for (TaskId p = node_locked(id).task.parent; p; p = node_locked(p).task.parent) ancestors.push_back(p);
  return ancestors;
}

TaskEvent& TaskWorkspace::publish_locked(TaskEventKind kind, const Node& node) {
  TaskEvent& event = pending_.emplace_back();
  event.sequence = next_sequence_++;
  event.kind = kind;
  event.time = clock_.now();
  event.task = node.task;
  event.ancestors = ancestors_locked(node.task.id);
  return event;
}

TaskId TaskWorkspace::add(SourceId source, TaskSpec spec) {
  TaskId id;
  {
    const std::lock_guard lock(mutex_);
    check_source_locked(source);
    if (auto problem = types_.check(spec.type, spec.params)) throw TaskError(*problem);
    if (spec.parent) {
      const Node& parent = node_locked(spec.parent);
      if (!parent.task.is_open()) {
        throw TaskError(fmt::format("cannot add a {} under {}: it is {}", spec.type, describe(parent.task),
                                    to_string(parent.task.status)));
      }
    }
    id = TaskId{next_id_++};
    Node node;
    node.task.id = id;
    node.task.type = std::move(spec.type);
    node.task.params = std::move(spec.params);
    node.task.parent = spec.parent;
    node.task.source = source;
    node.task.created = node.task.changed = clock_.now();
    Node& stored = nodes_.emplace(id, std::move(node)).first->second;
    index_.emplace(id.value, &stored);
    if (spec.parent) node_locked(spec.parent).task.children.push_back(id);
    publish_locked(TaskEventKind::Added, stored);
  }
  deliver_pending();
  return id;
}

void TaskWorkspace::modify(TaskId id, Parameters params) {
  {
    const std::lock_guard lock(mutex_);
    Node& node = node_locked(id);
    if (!node.task.is_open()) {
      throw TaskError(fmt::format("cannot modify {}: it is {}", describe(node.task), to_string(node.task.status)));
    }
    if (auto problem = types_.check(node.task.type, params)) throw TaskError(*problem);
    if (node.task.params == params) return;
    node.task.params = std::move(params);
    node.task.changed = clock_.now();
    publish_locked(TaskEventKind::Modified, node);
  }
  deliver_pending();
}

void TaskWorkspace::set_status_locked(Node& node, TaskStatus status) {
  if (node.task.status == status) return;
  if (!node.task.is_open()) {
    throw TaskError(fmt::format("cannot make {} {}: it is already {}", describe(node.task), to_string(status),
                                to_string(node.task.status)));
  }
  const TaskStatus previous = node.task.status;
  node.task.status = status;
  node.task.changed = clock_.now();
  publish_locked(TaskEventKind::StatusChanged, node).previous_status = previous;
  if (status == TaskStatus::Cancelled) {
    for (TaskId child : node.task.children) {
      Node& c = node_locked(child);
      if (c.task.is_open()) set_status_locked(c, TaskStatus::Cancelled);
    }
  }
}

void TaskWorkspace::set_status(TaskId id, TaskStatus status) {
  {
    const std::lock_guard lock(mutex_);
    set_status_locked(node_locked(id), status);
  }
  deliver_pending();
}

void TaskWorkspace::set_progress(TaskId id, double progress) {
  const std::lock_guard lock(mutex_);
  node_locked(id).task.progress = std::clamp(progress, 0.0, 1.0);
}

void TaskWorkspace::remove_locked(TaskId id) {
  const std::vector<TaskId> children = node_locked(id).task.children;
  for (TaskId child : children) remove_locked(child);
  Node& node = node_locked(id);
  publish_locked(TaskEventKind::Removed, node);
  if (node.task.parent) std::erase(node_locked(node.task.parent).task.children, id);
  index_.erase(id.value);
  nodes_.erase(id);
}

void TaskWorkspace::remove(TaskId id) {
  {
    const std::lock_guard lock(mutex_);
    remove_locked(id);
  }
  deliver_pending();
}

void TaskWorkspace::recommend(SourceId source, TaskId task, Recommendation value, std::string_view reason) {
  {
    const std::lock_guard lock(mutex_);
    check_source_locked(source);
    Node& node = node_locked(task);
    auto& recs = node.recommendations;
    const auto it = std::find_if(recs.begin(), recs.end(), [&](const auto& r) { return r.source == source; });
    const Recommendation previous = it == recs.end() ? Recommendation::Neutral : it->value;
    if (previous == value) return;
    if (value == Recommendation::Neutral) {
      recs.erase(it);
    } else if (it == recs.end()) {
      recs.push_back({source, value});
    } else {
      it->value = value;
    }
    TaskEvent& event = publish_locked(TaskEventKind::RecommendationChanged, node);
    event.recommender = source;
    event.recommendation = value;
    event.previous_recommendation = previous;
    event.reason = reason;
  }
  deliver_pending();
}

std::optional<Task> TaskWorkspace::find(TaskId id) const {
  const std::lock_guard lock(mutex_);
  const auto it = index_.find(id.value);
  if (it == index_.end()) return std::nullopt;
  return it->second->task;
}

std::vector<Task> TaskWorkspace::query(const TaskQuery& query) const {
  const std::lock_guard lock(mutex_);
  std::vector<Task> result;
  for (const auto& [id, node] : nodes_) {
    const Task& t = node.task;
    if (query.type && t.type != *query.type) continue;
    if (query.source && t.source != *query.source) continue;
    if (query.parent && t.parent != *query.parent) continue;
    if (query.open_only && !t.is_open()) continue;
    result.push_back(t);
  }
  return result;
}

Recommendation TaskWorkspace::recommendation(SourceId source, TaskId task) const {
  const std::lock_guard lock(mutex_);
  for (const auto& r : node_locked(task).recommendations) {
    if (r.source == source) return r.value;
  }
  return Recommendation::Neutral;
}

std::vector<SourceRecommendation> TaskWorkspace::recommendations(TaskId task) const {
  const std::lock_guard lock(mutex_);
  return node_locked(task).recommendations;
}

void TaskWorkspace::visit_open(const OpenTaskVisitor& visit) const {
  const std::lock_guard lock(mutex_);
  for (const auto& [id, node] : nodes_) {
    if (node.task.is_open()) visit(node.task, node.recommendations);
  }
}

Subscription TaskWorkspace::subscribe(TaskEventFilter filter, TaskEventListener listener) {
  return Subscription{subscribers_, subscribers_->add(std::move(filter), std::move(listener))};
}

// One thread at a time drains the queue, so that every listener sees every
// event in sequence order even when several threads change the workspace.
// The flag and the queue share the workspace's lock: an event queued while
// another thread delivers is always seen by that thread's next pop.
void TaskWorkspace::deliver_pending() {
  {
    const std::lock_guard lock(mutex_);
    if (delivering_ || pending_.empty()) return;
    delivering_ = true;
  }
  while (true) {
    TaskEvent event;
    {
      const std::lock_guard lock(mutex_);
      if (pending_.empty()) {
        delivering_ = false;
        return;
      }
      event = std::move(pending_.front());
      pending_.pop_front();
    }
    for (const auto& subscriber : subscribers_->snapshot()) {
      if (subscriber->active && subscriber->filter.matches(event)) {
        try {
          subscriber->listener(event);
        } catch (...) {
          // A listener that throws must not leave the queue stuck with the
          // delivering flag set; its exception still reaches the caller.
          const std::lock_guard lock(mutex_);
          delivering_ = false;
          throw;
        }
      }
    }
  }
}

}  // namespace mba
