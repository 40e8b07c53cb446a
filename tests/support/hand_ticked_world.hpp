#pragma once

// What a test that ticks motivations by hand stands on: a world (the
// office and the paper's application unless it names others), the
// framework's and the application's task types, the paper's seven
// sources, a workspace and a manual clock. A fixture derives from it (after
// ::testing::Test) and adds what its motivation needs.
#include <string>
#include <vector>

#include "core/clock.hpp"
#include "core/motivation.hpp"
#include "core/task_workspace.hpp"
#include "motivations/framework_tasks.hpp"
#include "office_world.hpp"

namespace mba::test {

struct HandTickedWorld : OfficeWorld {
  explicit HandTickedWorld(const WorldFiles& files = {}) : OfficeWorld(files) {
    tasks::register_tasks(types, application);
    percepts.odometry = {files.start.value_or(places.dock.position), 0.0};
  }
  // The context a motivation ticks in now, the robot where it is or moved
  // to `robot` first.
  MotivationContext context(SourceId self) { return {dtw, self, percepts, clock.now()}; }
  MotivationContext context(SourceId self, Vec2 robot) {
    percepts.odometry = {robot, 0.0};
    return context(self);
  }
  void stand_at(const std::string& place) { percepts.odometry = {*world.position_of(place), 0.0}; }
  [[nodiscard]] std::vector<std::string> open_types() const {
    std::vector<std::string> names;
    for (const Task& t : dtw.query({.open_only = true})) names.push_back(t.type);
    return names;
  }

  TaskTypeRegistry types;
  SourceRegistry sources;
  SourceId survive = sources.add({"Survive", "S", SourceKind::Instinctual});
  SourceId obey = sources.add({"Obey", "O", SourceKind::Instinctual});
  SourceId explore = sources.add({"Explore", "E", SourceKind::Instinctual});
  SourceId rest = sources.add({"Rest", "R", SourceKind::Instinctual});
  SourceId select = sources.add({"Select Task", "ST", SourceKind::Instinctual});
  SourceId navigate = sources.add({"Navigate", "N", SourceKind::Instinctual});
  SourceId plan = sources.add({"Plan", "P", SourceKind::Rational});
  ManualClock clock;
  TaskWorkspace dtw{types, sources, clock};
  Percepts percepts;
};

}  // namespace mba::test
