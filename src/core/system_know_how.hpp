#pragma once

#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/behavior.hpp"
#include "core/task.hpp"

namespace mba {

class TaskWorkspace;

// p: the behavior's parameters for a task. The default passes the task's own.
using ParameterTranslation = std::function<Parameters(const Task&)>;
// res: the task status a behavior's result means. The default is
// running -> active, succeeded -> succeeded, failed -> failed.
using ResultMapping = std::function<TaskStatus(const BehaviorResult&)>;

[[nodiscard]] TaskStatus standard_result_mapping(const BehaviorResult& result);

struct BehaviorBinding {
  std::string task_type;
  std::string behavior;
  ParameterTranslation translate;
  ResultMapping map_result;
};

// A behavior to activate this cycle, for the task it carries out.
struct BehaviorActivation {
  std::string_view behavior;
  TaskId task;
  Parameters params;
};

// SNOW, the System Know-hoW: which behavior carries out which primitive task
// type, with what parameters, and what its results mean for the task.
class SystemKnowHow {
 public:
  // Throws std::invalid_argument if the task type is bound already.
  void bind(std::string task_type, std::string behavior, ParameterTranslation translate = {},
            ResultMapping map_result = {});
  [[nodiscard]] const BehaviorBinding* binding_for(std::string_view task_type) const;
  [[nodiscard]] const std::vector<BehaviorBinding>& bindings() const { return bindings_; }

  // One activation per behavior, from the selected tasks (in id order) that
  // SNOW knows. When several map to one behavior, the newest drives it: it is
  // the most recent intention of the sources that selected it.
  [[nodiscard]] std::vector<BehaviorActivation> activations(std::span<const Task> selected) const;

  // Writes the behavior's result back into the workspace as the task's
  // status and progress. A task that another module has finished or removed
  // meanwhile is left as it is.
  void report(TaskWorkspace& workspace, const Task& task, const BehaviorResult& result) const;

 private:
  std::vector<BehaviorBinding> bindings_;
};

}  // namespace mba
