#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "application/architecture_section.hpp"
#include "application/atom_template.hpp"
#include "application/expression.hpp"
#include "core/settings.hpp"
#include "core/task_types.hpp"
#include "pddl/model.hpp"

namespace mba::app {

// An application as its file declares it (docs/APPLICATIONS.md): the task
// types the robot can be asked for, how each is done without the planner,
// and the planning model that lets the planner do them together.

// How long the robot stays once at a stage's place.
struct StayRule {
  enum class Kind {
    Seconds,  // `seconds` after arriving
    Period,   // through the task's period: from its start (it may wait) to its end; late is failed
  };
  Kind kind = Kind::Seconds;
  Expression seconds = Expression::parse("0");
};

// One stage of a recipe: the robot goes to `place` and stays there. The
// recipe's stages are done in order; a task with more than one has a
// `stage` parameter naming the one under way.
struct Stage {
  std::string name;   // empty for a recipe of one stage
  std::string place;  // a waypoint parameter of the task
  StayRule stay;
  // Time parameters of the task: a stay of seconds begins no sooner than
  // `opens` (the robot waits there) and must be over by `closes` (else the
  // task has failed). A registration desk's opening hours.
  std::optional<std::string> opens;
  std::optional<std::string> closes;
};

// The parameters that give a task its period: a time and an interval.
struct Period {
  std::string start;
  std::string duration;
};

struct FluentTemplate {
  AtomTemplate fluent;
  Expression value;
};

// A timed literal from the task's times: `holds` is true from `opens`
// until `closes` (absolute mission seconds).
struct Window {
  AtomTemplate holds;
  Expression opens;
  Expression closes;
};

// What a stage of the task changes in the problem while it is under way:
// the robot carrying a message is planned from there, not from its start.
struct StagePlanning {
  std::vector<AtomTemplate> facts;      // instead of the first stage's
  std::vector<AtomTemplate> robot_not;  // the robot's facts that no longer hold
  // What each task at this stage adds to the robot's fluents: a message on
  // board adds one to what it carries, whatever the others add.
  std::vector<FluentTemplate> robot_adds;
  bool one_at_a_time = false;  // only one task at a time can be at this stage for the planner
};

// A task the robot holds (it stays at its place and its window has come):
// the window is open from now, and the fluents say what remains.
struct UnderWay {
  std::optional<Expression> opens;
  std::vector<FluentTemplate> fluents;
};

// What a task adds to the planner's problem. Slots: {id} (its object),
// {robot}, its parameters, the application's constants, {now}.
struct TaskPlanning {
  std::string object_type;
  double priority = 1.0;
  std::vector<AtomTemplate> facts;
  std::vector<FluentTemplate> fluents;
  std::optional<Window> window;
  std::vector<AtomTemplate> goal;
  std::vector<AtomTemplate> first_stage_facts;  // the first stage's own facts
  std::map<std::string, StagePlanning, std::less<>> stages;
  std::optional<UnderWay> under_way;
  // Tasks of this type at one place whose periods overlap are planned as
  // one, over the union of their periods: the robot staying there keeps
  // them all, which one at a time could not.
  bool combine_overlapping = false;
};

// The parameters the framework gives every task of a file's types, which a
// file may neither declare nor set: `stage` (the recipe's stage under way),
// `request` (the request that made it) and `priority`.
[[nodiscard]] bool is_framework_param(std::string_view name);

struct TaskType {
  TaskTypeInfo info;
  std::optional<Period> period;
  std::vector<Stage> recipe;
  std::optional<TaskPlanning> planning;
  int line = 0;  // where the file declares it

  [[nodiscard]] const Stage* stage(std::string_view name) const;
  // Whether a task of this type must be done by a time: it stays through
  // its period, or a stage of its recipe closes (a desk's hours). Late is failed.
  [[nodiscard]] bool has_deadline() const;
};

// What a plan's action means for the robot.
struct ActionMeaning {
  enum class Role {
    Move,    // go to the place (the argument `place`)
    AtTask,  // at the place, the task's recipe does the work: done when its stage `until` (or the task) is
    Stay,    // at the place, with no task behind it, the robot stands still for the action's planned
             // duration: charging at the dock
  };
  std::string action;
  Role role = Role::Move;
  std::size_t place = 0;             // argument index
  std::optional<std::size_t> task;   // argument index of the task's object
  std::optional<std::string> until;  // AtTask: the stage whose end completes the action
  bool hold = false;                 // Plan keeps the robot there with a Rest of its own (always for Stay)
};

// Goals a plan takes on only where they cost it no time: in what the robot
// would spend waiting anyway (charging while a talk is minutes away), so
// that what is asked for later finds the robot ready. Tried while `worth`
// (slots: constants, {speed}, {battery}) is above zero.
struct SpareTimeGoal {
  std::vector<AtomTemplate> goal;
  Expression worth;
};

struct PlanningModel {
  std::filesystem::path domain_file;
  pddl::Domain domain;
  std::string robot_object;
  std::string robot_type;
  std::string place_type;
  std::string distance;        // the function (distance ?from ?to), in metres
  bool dock_is_place = false;  // the dock is a place of the problem too, named `dock`
  // The function (to-dock ?place), in metres: what a plan needs to keep the
  // battery above what Survive asks for wherever it sends the robot.
  std::optional<std::string> to_dock;
  AtomTemplate at;  // the robot at {place}
  std::vector<AtomTemplate> facts;
  std::vector<FluentTemplate> fluents;  // slots: constants, {speed}, {battery}
  // What differs when the robot is pushed to its limits, besides its top
  // speed: a goal is set aside, or found out of reach, only when not even
  // the plan at its limits meets it (the battery down to Survive's floor
  // rather than the planning reserve).
  std::vector<FluentTemplate> at_limits;
  std::optional<pddl::Metric> metric;
  std::vector<SpareTimeGoal> spare_time;
  std::vector<ActionMeaning> actions;
  // The constant that the battery's drain per metre, as the robot measures
  // it, replaces once measured: plans then count the battery as Survive
  // does, not by a figure set on the safe side for every robot.
  std::optional<std::string> measured_drain;

  [[nodiscard]] const ActionMeaning* meaning_of(std::string_view action) const;
};

struct Application {
  std::string name;
  std::filesystem::path file;
  std::string description;
  std::map<std::string, double, std::less<>> constants;
  std::vector<TaskType> types;  // in the file's order
  std::optional<PlanningModel> planning;
  // The robot's parts, when the file gives them: laid over the paper's
  // robot for every scenario of the application.
  std::optional<ArchitectureSection> architecture;

  [[nodiscard]] const TaskType* find(std::string_view type) const;
};

// The application's constants, with the values `settings` (a motivation's)
// give: by a constant's name (message_seconds: 8), or under `constants`;
// declares both. Throws SettingError for a value that is not a number.
[[nodiscard]] std::map<std::string, double, std::less<>> constants_with(const Application& app, Settings& settings);

// The task type a setting names by key (planner priorities): the type's
// own name, or `guard` and `delivery` for the paper's two, as before
// applications were files.
[[nodiscard]] std::string type_named(std::string_view key);

}  // namespace mba::app
