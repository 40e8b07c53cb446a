#pragma once

#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <stdexcept>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/clock.hpp"
#include "core/recommendation.hpp"
#include "core/sources.hpp"
#include "core/subscription.hpp"
#include "core/task.hpp"
#include "core/task_event.hpp"
#include "core/task_types.hpp"

namespace mba {

// A request that the workspace refuses: unknown task or type, parameters that
// do not fit, a change to a task that is already done.
class TaskError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TaskSpec {
  std::string type;
  Parameters params;
  TaskId parent;  // none for a root task
};

// q: which tasks to return; every condition that is set must hold.
struct TaskQuery {
  std::optional<std::string> type;
  std::optional<SourceId> source;
  std::optional<TaskId> parent;
  bool open_only = false;
};

// The Dynamic Task Workspace (DTW): the tree of tasks through which
// motivational sources interact (m: add/modify, q: query, e: events, rec).
//
// Thread-safe. Events are delivered outside the workspace's lock, one at a
// time and in the order the changes were made, to every matching listener;
// a listener may change the workspace, and the events of its changes are
// delivered after the current one. When another thread is delivering, a
// change returns before its event is delivered (by that thread).
class TaskWorkspace {
 public:
  using OpenTaskVisitor = std::function<void(const Task&, std::span<const SourceRecommendation>)>;

  TaskWorkspace(const TaskTypeRegistry& types, const SourceRegistry& sources, const Clock& clock);
  TaskWorkspace(const TaskWorkspace&) = delete;
  TaskWorkspace& operator=(const TaskWorkspace&) = delete;
  ~TaskWorkspace();

  // m: every call throws TaskError when it cannot be carried out.
  TaskId add(SourceId source, TaskSpec spec);
  void modify(TaskId id, Parameters params);
  // Cancelling a task cancels its open descendants too. A task that has
  // succeeded, failed or been cancelled keeps that status.
  void set_status(TaskId id, TaskStatus status);
  // Progress is queryable but raises no event: it changes on every cycle.
  void set_progress(TaskId id, double progress);
  // Removes the task and its subtree (descendants' events first).
  void remove(TaskId id);
  // rec: replaces the source's previous recommendation for the task.
  // `reason` says why, in the event it publishes (a recommendation
  // unchanged publishes nothing, whatever its reason).
  void recommend(SourceId source, TaskId task, Recommendation value, std::string_view reason = {});

  // q
  [[nodiscard]] const TaskTypeRegistry& types() const { return types_; }
  [[nodiscard]] const SourceRegistry& sources() const { return sources_; }
  [[nodiscard]] std::optional<Task> find(TaskId id) const;
  [[nodiscard]] std::vector<Task> query(const TaskQuery& query = {}) const;
  [[nodiscard]] Recommendation recommendation(SourceId source, TaskId task) const;
  [[nodiscard]] std::vector<SourceRecommendation> recommendations(TaskId task) const;
  // Calls `visit` for each open task in id order, under the workspace's lock:
  // the visitor must not call the workspace.
  void visit_open(const OpenTaskVisitor& visit) const;

  // e
  [[nodiscard]] Subscription subscribe(TaskEventFilter filter, TaskEventListener listener);

 private:
  struct Node {
    Task task;
    std::vector<SourceRecommendation> recommendations;  // non-neutral only
  };

  Node& node_locked(TaskId id);
  const Node& node_locked(TaskId id) const;
  void check_source_locked(SourceId source) const;
  std::vector<TaskId> ancestors_locked(TaskId id) const;
  TaskEvent& publish_locked(TaskEventKind kind, const Node& node);
  void set_status_locked(Node& node, TaskStatus status);
  void remove_locked(TaskId id);
  void deliver_pending();

  const TaskTypeRegistry& types_;
  const SourceRegistry& sources_;
  const Clock& clock_;

  mutable std::mutex mutex_;
  std::map<TaskId, Node> nodes_;  // id order, for visits and queries
  // The same nodes by id: a map's lookups miss the cache at every level once
  // there are thousands of tasks, and motivations look tasks up all the time.
  std::unordered_map<std::uint64_t, Node*> index_;
  std::uint64_t next_id_ = 1;
  std::uint64_t next_sequence_ = 1;
  std::deque<TaskEvent> pending_;
  bool delivering_ = false;

  std::shared_ptr<SubscriberList> subscribers_ = std::make_shared<SubscriberList>();
};

}  // namespace mba
