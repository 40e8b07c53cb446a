#pragma once

// Registries for core tests: a few of the paper's task types and sources.

#include "core/clock.hpp"
#include "core/task_workspace.hpp"

namespace mba::testing {

inline TaskTypeRegistry paper_task_types() {
  TaskTypeRegistry types;
  types.add({"Avoid", "A", {}, true, {}});
  types.add({"Wander", "W", {}, true, {}});
  types.add({"Goto", "G2", {{"target", ParamKind::Point, true, true}}, true, {}});
  types.add({"Guard",
             "G",
             {{"area", ParamKind::Waypoint, true, true},
              {"start", ParamKind::Time, true, false},
              {"duration", ParamKind::Interval, true, false}},
             false,
             {}});
  types.add({"Deliver-Message",
             "D",
             {{"from", ParamKind::Waypoint, true, true}, {"to", ParamKind::Waypoint, true, true}},
             false,
             {}});
  types.add({"ProceedTo", "P", {{"destination", ParamKind::Waypoint, true, true}}, false, {}});
  return types;
}

struct Sources {
  SourceRegistry registry;
  SourceId survive = registry.add({"Survive", "S", SourceKind::Instinctual});
  SourceId obey = registry.add({"Obey", "O", SourceKind::Instinctual});
  SourceId explore = registry.add({"Explore", "E", SourceKind::Instinctual});
  SourceId select_task = registry.add({"Select Task", "ST", SourceKind::Instinctual});
  SourceId navigate = registry.add({"Navigate", "N", SourceKind::Rational});
  SourceId plan = registry.add({"Plan", "P", SourceKind::Rational});
};

// A workspace with its registries and a manual clock.
struct Workspace {
  TaskTypeRegistry types = paper_task_types();
  Sources sources;
  ManualClock clock;
  TaskWorkspace dtw{types, sources.registry, clock};

  TaskId deliver(std::string from, std::string to, TaskId parent = {}) {
    return dtw.add(
        sources.obey,
        {"Deliver-Message", {{"from", WaypointRef{std::move(from)}}, {"to", WaypointRef{std::move(to)}}}, parent});
  }
  TaskId proceed(std::string to, TaskId parent = {}) {
    return dtw.add(sources.select_task, {"ProceedTo", {{"destination", WaypointRef{std::move(to)}}}, parent});
  }
};

}  // namespace mba::testing
