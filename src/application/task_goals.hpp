#pragma once

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "application/application.hpp"
#include "core/task.hpp"
#include "reactive/goal.hpp"

namespace mba::app {

// A goal for the planner, and the DTW's tasks it stands for: its own first,
// then those combined with it. A combined goal's members (goal.members)
// stand for those tasks one each, in the same order.
struct TaskGoal {
  reactive::Goal goal;
  std::vector<TaskId> tasks;
};

// Makes the planner's goals from the DTW's high-level tasks, as their
// types' planning declarations say: what each adds to the problem at the
// stage it is at, and while the robot holds it.
class GoalMaker {
 public:
  // Whether the robot is keeping `task` at `place` now (its stay begun there).
  using Held = std::function<bool(const Task& task, const std::string& place)>;
  // Whether a name is taken in the problem already (a waypoint's).
  using Taken = std::function<bool(std::string_view name)>;

  // `priorities` replace the declared ones, by type name.
  GoalMaker(const Application& app, std::map<std::string, double, std::less<>> constants,
            std::map<std::string, double, std::less<>> priorities = {});

  // One goal per open task of a type that plans (in id order), or per
  // group of tasks combined (named after all of them: g1-g2, each of them
  // a member too); other tasks are left out.
  [[nodiscard]] std::vector<TaskGoal> goals(const std::vector<Task>& open, double now, const Held& held,
                                            const Taken& taken) const;

  // A task's object in the problem: its request's id when that is a plain
  // name nothing else has, else one made of the object type's first letter
  // and the task's id (g12).
  [[nodiscard]] std::string object_name(const Task& task, const TaskType& type, const Taken& taken) const;

 private:
  const Application& app_;
  std::map<std::string, double, std::less<>> constants_;
  std::map<std::string, double, std::less<>> priorities_;
};

}  // namespace mba::app
