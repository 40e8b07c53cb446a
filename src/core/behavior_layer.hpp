#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/arbitration.hpp"
#include "core/behavior.hpp"
#include "core/decision_observer.hpp"
#include "core/selection.hpp"
#include "core/system_know_how.hpp"
#include "core/task_workspace.hpp"

namespace mba {

struct CycleOutput {
  MotorCommand command;
  std::optional<PoseEstimate> pose_estimate;  // from a behavior such as Localize
};

// One decision cycle below the motivations: Selection picks the tasks, SNOW
// turns them into behavior activations and parameters, the active behaviors
// compute, arbitration chooses what reaches the actuators, and the results
// and the exploitation go back (res to the DTW through SNOW, exploitation to
// the observers).
class BehaviorLayer {
 public:
  BehaviorLayer(TaskWorkspace& workspace, const SystemKnowHow& snow, std::unique_ptr<Arbiter> arbiter);

  // Behaviors compute in the order they were added; one that gives a pose
  // estimate (Localize) should come first, so that the others use it in the
  // same cycle. Throws std::invalid_argument on a duplicate name.
  void add_behavior(std::string name, std::unique_ptr<Behavior> behavior);
  void add_observer(DecisionObserver& observer) { observers_.push_back(&observer); }

  CycleOutput cycle(Percepts percepts, TimePoint now);

  [[nodiscard]] const std::vector<TaskId>& selected() const { return selected_; }
  [[nodiscard]] bool is_active(std::string_view behavior) const;
  [[nodiscard]] bool is_exploited(std::string_view behavior) const;
  [[nodiscard]] std::vector<std::string> behavior_names() const;

 private:
  struct Slot {
    std::string name;
    std::unique_ptr<Behavior> behavior;
    TaskId task;  // none while inactive
    Parameters params;
    bool exploited = false;
  };

  const Slot* slot(std::string_view name) const;
  void update_selection(const std::vector<Task>& selected, TimePoint now);
  void update_activations(const std::vector<BehaviorActivation>& activations, TimePoint now);
  void release_task(Slot& slot);

  TaskWorkspace& workspace_;
  const SystemKnowHow& snow_;
  std::unique_ptr<Arbiter> arbiter_;
  std::vector<Slot> slots_;
  std::vector<DecisionObserver*> observers_;
  std::vector<TaskId> selected_;
  std::vector<Task> selected_tasks_;  // reused from cycle to cycle
};

}  // namespace mba
