#pragma once

#include <optional>
#include <string>

#include "pddl/ground_task.hpp"
#include "pddl/plan.hpp"

namespace mba::pddl {

struct ValidationOptions {
  // Happenings closer than this are simultaneous, as with VAL's -t (its
  // default is 0.01 s). Simultaneous happenings that interfere make a plan
  // invalid (PDDL 2.1's mutual exclusion), so a planner must separate them
  // by at least this.
  double tolerance = 0.01;
  // How far a step's duration may be from the domain's: planners print
  // durations rounded, or computed in their own arithmetic (OPTIC gives
  // 96.667 for 96.668625), whatever separation they keep.
  double duration_tolerance = 0.01;
};

struct Violation {
  int plan_line = 0;  // of the step at fault; 0 for the goal or a timed literal
  std::string message;
  std::optional<std::size_t> step;  // the index of the step at fault
  // A step whose duration is not the one the domain fixes in the state it
  // starts in: that one (a plan re-timed from another state is mended with it).
  std::optional<double> expected_duration;
};

struct ValidationResult {
  bool valid = false;
  double makespan = 0.0;
  std::optional<double> metric;
  std::optional<Violation> violation;

  // "valid: makespan 63.2, metric 63.2", or "invalid: line 3: ..."
  [[nodiscard]] std::string describe() const;
};

// Checks a temporal plan against PDDL 2.1/2.2 semantics as VAL applies them:
// at-start conditions before a start, at-end conditions before an end,
// invariants over the open interval between, effects at their happenings,
// timed initial literals at their times, durations as the domain defines
// them, no interfering happenings within the tolerance, the goal at the end.
ValidationResult validate(const GroundTask& task, const Plan& plan, const ValidationOptions& options = {});

}  // namespace mba::pddl
