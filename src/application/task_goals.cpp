#include "application/task_goals.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>

#include "application/recipe.hpp"
#include "io/plain_name.hpp"

namespace mba::app {
namespace {

// A task as the templates see it: its parameters by name, as the names and
// numbers they fill, with its period possibly widened by combining.
struct Member {
  const Task* task = nullptr;
  const TaskType* type = nullptr;
  const Stage* stage = nullptr;
  std::map<std::string, std::string, std::less<>> names;
  std::map<std::string, double, std::less<>> numbers;
};

Member member_of(const Task& task, const TaskType& type) {
  Member m{&task, &type, current_stage(type, task), {}, {}};
  for (const auto& [name, value] : task.params) {
    if (const auto* w = std::get_if<WaypointRef>(&value)) m.names[name] = w->name;
    if (const auto* s = std::get_if<std::string>(&value)) m.names[name] = *s;
    if (const auto* t = std::get_if<TimePoint>(&value)) m.numbers[name] = to_seconds(*t);
    if (const auto* d = std::get_if<Duration>(&value)) m.numbers[name] = to_seconds(*d);
    if (const auto* n = std::get_if<double>(&value)) m.numbers[name] = *n;
  }
  return m;
}

double period_start(const Member& m) { return m.numbers.at(m.type->period->start); }
double period_end(const Member& m) { return period_start(m) + m.numbers.at(m.type->period->duration); }
// Where the task's one stage stands (checked with combine_overlapping).
const std::string& place_name(const Member& m) { return m.names.at(m.stage->place); }

bool plain_name(const std::string& s) { return is_plain_name(s, {.letter_first = true, .lowercase_only = true}); }

// What every goal of one call of GoalMaker::goals is made with.
struct Making {
  const Application& app;
  const std::map<std::string, double, std::less<>>& constants;
  const std::map<std::string, double, std::less<>>& priorities;
  double now;
  const GoalMaker::Held& held;
  const GoalMaker::Taken& taken;
};

// one_at_a_time stages given to a goal already, by type and stage.
using StagesTaken = std::map<std::string, bool, std::less<>>;

// The numbers a template of `of` reads: now, its parameters, the constants.
auto numbers_of(const Making& k, const Member& of) {
  return [&k, &of](std::string_view name) -> std::optional<double> {
    if (name == "now") return k.now;
    if (const auto it = of.numbers.find(name); it != of.numbers.end()) return it->second;
    if (const auto it = k.constants.find(name); it != k.constants.end()) return it->second;
    return std::nullopt;
  };
}

// Under way when the robot keeps any of them and its window has come.
bool any_under_way(const Making& k, const std::vector<Member>& members, const std::vector<std::size_t>& group) {
  const TaskPlanning& planning = *members[group.front()].type->planning;
  for (const std::size_t i : group) {
    const Member& each = members[i];
    const auto place = place_of(*each.stage, *each.task);
    const bool opened = !planning.window || k.now >= planning.window->opens.evaluate(numbers_of(k, each));
    if (place && k.held(*each.task, *place) && opened) return true;
  }
  return false;
}

// The member that stands for the group: the first, its period the union of theirs.
Member standing_for(const std::vector<Member>& members, const std::vector<std::size_t>& group) {
  Member m = members[group.front()];
  if (group.size() == 1) return m;
  double from = period_start(m);
  double to = period_end(m);
  for (const std::size_t i : group) {
    from = std::min(from, period_start(members[i]));
    to = std::max(to, period_end(members[i]));
  }
  m.numbers[m.type->period->start] = from;
  m.numbers[m.type->period->duration] = to - from;
  return m;
}

// The stage the planner plans `m` from: its own, unless that stage is one
// at a time and another task holds it, then its first.
const StagePlanning* planned_stage(const Member& m, StagesTaken& stage_taken) {
  const TaskType& type = *m.type;
  const TaskPlanning& planning = *type.planning;
  const auto it = planning.stages.find(m.stage->name);
  if (it == planning.stages.end()) return nullptr;
  if (!it->second.one_at_a_time) return &it->second;
  bool& busy = stage_taken[type.info.name + "/" + m.stage->name];
  if (!busy) {
    busy = true;
    return &it->second;
  }
  const auto first = planning.stages.find(type.recipe.front().name);
  return first != planning.stages.end() ? &first->second : nullptr;
}

// The goal of a group of members (one, or several combined into one
// period over their union), named `id`.
TaskGoal make_goal(const Making& k, const std::vector<Member>& members, const std::vector<std::size_t>& group,
                   const std::string& id, StagesTaken& stage_taken) {
  const bool under_way = any_under_way(k, members, group);
  const Member m = standing_for(members, group);
  const TaskType& type = *m.type;
  const TaskPlanning& planning = *type.planning;
  TaskGoal tg;
  reactive::Goal& g = tg.goal;
  g.id = id;
  for (const std::size_t i : group) tg.tasks.push_back(members[i].task->id);
  const auto* priority = m.task->params.get<double>("priority");
  const auto declared = k.priorities.find(type.info.name);
  g.priority = priority != nullptr ? *priority : declared != k.priorities.end() ? declared->second : planning.priority;
  const auto slot = [&](std::string_view name) -> std::string {
    if (name == "id") return g.id;
    if (name == "robot") return k.app.planning->robot_object;
    return m.names.find(name)->second;  // the file was checked: every slot is a parameter
  };
  const auto numbers = numbers_of(k, m);
  reactive::ProblemPart& part = g.part;
  part.objects.push_back({g.id, planning.object_type});
  for (const auto& f : planning.facts) part.facts.push_back(f.fill(slot));
  if (const StagePlanning* stage = planned_stage(m, stage_taken)) {
    for (const auto& f : stage->facts) part.facts.push_back(f.fill(slot));
    for (const auto& f : stage->robot_not) part.retracted.push_back(f.fill(slot));
    for (const auto& f : stage->robot_adds) part.adds.push_back({f.fluent.fill(slot), f.value.evaluate(numbers)});
  }
  for (const auto& f : planning.fluents) {
    double value = f.value.evaluate(numbers);
    if (under_way && planning.under_way) {
      const pddl::Atom atom = f.fluent.fill(slot);
      for (const auto& u : planning.under_way->fluents)
        if (u.fluent.fill(slot) == atom) value = u.value.evaluate(numbers);
    }
    part.fluents.push_back({f.fluent.fill(slot), value});
  }
  if (planning.window) {
    const pddl::Atom holds = planning.window->holds.fill(slot);
    const double opens = under_way && planning.under_way && planning.under_way->opens
                             ? planning.under_way->opens->evaluate(numbers)
                             : planning.window->opens.evaluate(numbers);
    const double closes = planning.window->closes.evaluate(numbers);
    part.timed.push_back({opens, holds, true});
    part.timed.push_back({closes, holds, false});
    g.deadline = closes;
  }
  for (const auto& a : planning.goal) part.goal.push_back(a.fill(slot));
  return tg;
}

}  // namespace

GoalMaker::GoalMaker(const Application& app, std::map<std::string, double, std::less<>> constants,
                     std::map<std::string, double, std::less<>> priorities)
    : app_(app), constants_(std::move(constants)), priorities_(std::move(priorities)) {}

std::string GoalMaker::object_name(const Task& task, const TaskType& type, const Taken& taken) const {
  const auto* request = task.params.get<std::string>("request");
  const std::string& robot = app_.planning->robot_object;
  if (request != nullptr && plain_name(*request) && *request != robot && !taken(*request)) return *request;
  return fmt::format("{}{}", type.planning->object_type.substr(0, 1), task.id.value);
}

std::vector<TaskGoal> GoalMaker::goals(const std::vector<Task>& open, double now, const Held& held,
                                       const Taken& taken) const {
  // Tasks combined with an earlier one: of any type that combines, at its
  // place, their periods overlapping the union so far (a chain of overlaps
  // joins tasks that do not overlap each other directly). The whole is
  // planned as the first one's type (`open` in the application's order):
  // one stay keeps them all, as the robot without the planner keeps a
  // Guard and a talk in one room.
  std::vector<Member> members;
  for (const Task& t : open) {
    const TaskType* type = app_.find(t.type);
    if (type != nullptr && type->planning && current_stage(*type, t) != nullptr) members.push_back(member_of(t, *type));
  }
  std::vector<std::vector<std::size_t>> groups;
  std::vector<bool> taken_member(members.size(), false);
  for (std::size_t i = 0; i < members.size(); ++i) {
    if (taken_member[i]) continue;
    taken_member[i] = true;
    std::vector<std::size_t> group{i};
    const Member& first = members[i];
    if (first.type->planning->combine_overlapping) {
      const std::string& place = place_name(first);
      double from = period_start(first);
      double to = period_end(first);
      for (bool grew = true; grew;) {
        grew = false;
        for (std::size_t j = 0; j < members.size(); ++j) {
          const Member& m = members[j];
          if (taken_member[j] || !m.type->planning->combine_overlapping || place_name(m) != place) continue;
          if (!(period_start(m) < to && from < period_end(m))) continue;
          taken_member[j] = true;
          grew = true;
          group.push_back(j);
          from = std::min(from, period_start(m));
          to = std::max(to, period_end(m));
        }
      }
    }
    groups.push_back(std::move(group));
  }

  const Making making{app_, constants_, priorities_, now, held, taken};
  std::vector<TaskGoal> out;
  StagesTaken stage_taken;
  for (const auto& group : groups) {
    std::vector<std::string> ids;
    for (const std::size_t i : group) ids.push_back(object_name(*members[i].task, *members[i].type, taken));
    // Several combined are named after them all, and each can be kept alone
    // too, for when the whole cannot.
    TaskGoal tg = make_goal(making, members, group, fmt::format("{}", fmt::join(ids, "-")), stage_taken);
    if (group.size() > 1) {
      for (std::size_t k = 0; k < group.size(); ++k) {
        StagesTaken own;
        tg.goal.members.push_back(make_goal(making, members, {group[k]}, ids[k], own).goal);
      }
    }
    out.push_back(std::move(tg));
  }
  return out;
}

}  // namespace mba::app
