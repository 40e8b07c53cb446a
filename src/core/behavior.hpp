#pragma once

#include <optional>
#include <string>

#include "core/parameters.hpp"
#include "core/percepts.hpp"

namespace mba {

enum class BehaviorState { Running, Succeeded, Failed };

[[nodiscard]] std::string_view to_string(BehaviorState state);

// The paper's res: how the behavior is doing on the task it was given.
struct BehaviorResult {
  BehaviorState state = BehaviorState::Running;
  double progress = 0.0;  // in [0, 1]
  std::string detail;     // why it failed, for people reading the log
};

struct BehaviorOutput {
  std::optional<MotorCommand> command;  // none: it does not want the actuators now
  BehaviorResult result;
  // Information for the other modules rather than the actuators (Localize).
  std::optional<PoseEstimate> pose_estimate;
};

// A behavior-producing module (BPM). SNOW activates it with the parameters of
// the task it carries out; while active it is computed each cycle, and its
// command competes in arbitration with the other active behaviors'.
//
// To add one: derive from Behavior, register a factory by name in a
// BehaviorRegistry and bind a task type to it in SNOW (docs/EXTENDING.md).
class Behavior {
 public:
  virtual ~Behavior() = default;
  // On activation, and again whenever the parameters change while active.
  virtual void activate(const Parameters& params) { (void)params; }
  virtual void deactivate() {}
  virtual BehaviorOutput compute(const Percepts& percepts, TimePoint now) = 0;
};

}  // namespace mba
