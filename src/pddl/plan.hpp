#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mba::pddl {

// One line of a temporal plan in the IPC format: "0.000: (goto r p1 p3) [20.000]".
// An instantaneous action has no duration.
struct PlanStep {
  double time = 0.0;
  std::string action;
  std::vector<std::string> args;
  std::optional<double> duration;
  int line = 0;  // in the text it was read from; 0 when built in code

  [[nodiscard]] double end() const { return time + duration.value_or(0.0); }
  [[nodiscard]] std::string signature() const;  // "(goto r p1 p3)"
  bool operator==(const PlanStep& other) const {
    return time == other.time && action == other.action && args == other.args && duration == other.duration;
  }
};

struct Plan {
  std::vector<PlanStep> steps;
  bool operator==(const Plan&) const = default;

  [[nodiscard]] double makespan() const;
};

// Reads a plan: one step per line, ';' comments and blank lines ignored.
// Throws SyntaxError with the line and column of a malformed step.
Plan parse_plan(std::string_view text, const std::string& file);

// Several plans in one text, as anytime planners print them: a new plan
// starts after a comment announcing one ("; Plan found ...", ";;;; Solution
// Found") or where a step's time goes back. Garbage lines are errors, as in
// parse_plan.
std::vector<Plan> parse_plans(std::string_view text, const std::string& file);

// What of a planner's output the plan reader should see: the lines shaped
// like a plan step and the comments (which announce new plans); every other
// line becomes blank, so that line numbers still point into the output.
std::string plan_lines(std::string_view text);

// The plan in the IPC format, times and durations with `decimals` digits.
std::string write_plan(const Plan& plan, int decimals = 6);

// The steps in the order of their start times, those at one time as they were.
void sort_by_time(Plan& plan);

// The plan as write_plan prints it: each start and each end rounded to
// `decimals` digits, the duration the difference. Rounding the start and
// the duration each on its own would not do: a start printed at 9.317544
// could then come before the end it follows, printed at 9.317545. The
// durations move by less than a unit of the last digit, well inside a
// validator's duration tolerance.
Plan on_print_grid(const Plan& plan, int decimals = 6);

}  // namespace mba::pddl
