#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/recommendation.hpp"
#include "core/task.hpp"

namespace mba {

enum class TaskEventKind : std::uint8_t { Added, Modified, StatusChanged, Removed, RecommendationChanged };

[[nodiscard]] std::string_view to_string(TaskEventKind kind);

// The paper's e: what happened to a task. `task` is a snapshot taken when the
// change was made (for Removed, the task as it was just before removal).
struct TaskEvent {
  std::uint64_t sequence = 0;  // a run's events are numbered 1, 2, 3 ... in delivery order
  TaskEventKind kind = TaskEventKind::Added;
  TimePoint time;
  Task task;
  std::vector<TaskId> ancestors;                     // parent first, root last
  TaskStatus previous_status = TaskStatus::Pending;  // StatusChanged
  SourceId recommender;                              // RecommendationChanged
  Recommendation recommendation = Recommendation::Neutral;
  Recommendation previous_recommendation = Recommendation::Neutral;
  std::string reason;  // RecommendationChanged: why, when the source says
};

// A set of event kinds, as a bit mask.
class TaskEventKinds {
 public:
  constexpr TaskEventKinds() = default;
  constexpr TaskEventKinds(std::initializer_list<TaskEventKind> kinds) {
    for (auto k : kinds) bits_ |= bit(k);
  }
  [[nodiscard]] static constexpr TaskEventKinds all() { return TaskEventKinds{0x1F}; }
  [[nodiscard]] constexpr bool contains(TaskEventKind k) const { return (bits_ & bit(k)) != 0; }

 private:
  constexpr explicit TaskEventKinds(std::uint8_t bits) : bits_(bits) {}
  static constexpr std::uint8_t bit(TaskEventKind k) {
    return static_cast<std::uint8_t>(1U << static_cast<unsigned>(k));
  }
  std::uint8_t bits_ = 0;
};

// Which events a subscriber wants: every condition that is set must hold.
struct TaskEventFilter {
  std::optional<std::string> type;  // only tasks of this type
  std::optional<TaskId> subtree;    // only this task and its descendants
  TaskEventKinds kinds = TaskEventKinds::all();

  [[nodiscard]] bool matches(const TaskEvent& event) const;
};

}  // namespace mba
