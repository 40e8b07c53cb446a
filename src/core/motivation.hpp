#pragma once

#include <string>
#include <string_view>

#include "core/percepts.hpp"
#include "core/plugin_registry.hpp"
#include "core/recommendation.hpp"
#include "core/sources.hpp"
#include "core/task_workspace.hpp"

namespace mba {

// What a motivation sees during one tick: the workspace, as itself (its
// submissions and recommendations are tagged with its source), the latest
// percepts, and the time.
class MotivationContext {
 public:
  MotivationContext(TaskWorkspace& workspace, SourceId self, const Percepts& percepts, TimePoint now)
      : workspace_(workspace), self_(self), percepts_(percepts), now_(now) {}

  [[nodiscard]] TaskWorkspace& workspace() const { return workspace_; }
  [[nodiscard]] SourceId self() const { return self_; }
  [[nodiscard]] const Percepts& percepts() const { return percepts_; }
  [[nodiscard]] TimePoint now() const { return now_; }

  // m, as this source
  TaskId submit(std::string type, Parameters params = {}, TaskId parent = {}) const {
    return workspace_.add(self_, {std::move(type), std::move(params), parent});
  }
  // rec, as this source
  void recommend(TaskId task, Recommendation value, std::string_view reason = {}) const {
    workspace_.recommend(self_, task, value, reason);
  }

 private:
  TaskWorkspace& workspace_;
  SourceId self_;
  const Percepts& percepts_;
  TimePoint now_;
};

// A motivational source: a drive that adds and modifies tasks in the DTW,
// subscribes to its events and recommends or discourages tasks. Each one is
// ticked at its own rate, independently of the others.
//
// To add one: derive from Motivation, register it by name with its trace
// abbreviation in a MotivationRegistry (docs/EXTENDING.md).
class Motivation {
 public:
  virtual ~Motivation() = default;
  [[nodiscard]] virtual SourceKind kind() const = 0;
  [[nodiscard]] virtual Duration period() const = 0;
  // Once, before the first tick: the place to subscribe to task events.
  virtual void start(MotivationContext& context) { (void)context; }
  virtual void tick(MotivationContext& context) = 0;
};

struct MotivationMeta {
  std::string abbreviation;  // as the trace prints its source: "ST" for Select Task
};

class Behavior;
using BehaviorRegistry = PluginRegistry<Behavior>;
using MotivationRegistry = PluginRegistry<Motivation, MotivationMeta>;

}  // namespace mba
