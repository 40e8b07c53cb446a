#include "pddl/validator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include "pddl/interference.hpp"

namespace mba::pddl {

std::string ValidationResult::describe() const {
  if (valid)
    return metric ? fmt::format("valid: makespan {:.6f}, metric {:.6f}", makespan, *metric)
                  : fmt::format("valid: makespan {:.6f}", makespan);
  if (!violation) return "invalid";
  if (violation->plan_line > 0)
    return fmt::format("invalid: plan line {}: {}", violation->plan_line, violation->message);
  return "invalid: " + violation->message;
}

namespace {

// The order at one instant. A durative action of duration 0 (IPC 2004 UMTS
// has them, and VAL takes them) ends after the starts.
enum class HappeningKind { End, TimedLiteral, Start, ZeroEnd };

struct Happening {
  double time = 0.0;
  HappeningKind kind = HappeningKind::Start;
  std::size_t index = 0;  // plan step or timed literal
};

class Validator {
 public:
  Validator(const GroundTask& task, const Plan& plan, const ValidationOptions& options)
      : task_(task), plan_(plan), options_(options) {}

  ValidationResult run() {
    result_.makespan = plan_.makespan();
    if (!resolve_steps()) return result_;
    build_happenings();
    if (!check_mutex()) return result_;
    State state = task_.initial;
    std::vector<bool> running(plan_.steps.size(), false);
    for (const auto& h : happenings_) {
      if (h.kind == HappeningKind::TimedLiteral && h.time > result_.makespan) break;
      if (!happen(h, state, running)) return result_;
      for (std::size_t i = 0; i < running.size(); ++i) {
        if (!running[i]) continue;
        const GroundAction& a = action_of(i);
        if (!a.over_all.holds(state, duration_of(i)))
          return fail(i,
                      fmt::format("{} at {:.6f}: its invariant {} is false at {:.6f}", plan_.steps[i].signature(),
                                  plan_.steps[i].time, task_.first_unmet(a.over_all, state, duration_of(i)), h.time));
      }
    }
    if (!task_.goal.holds(state))
      return fail_plan(
          fmt::format("the goal is not met at the end of the plan: {}", task_.first_unmet(task_.goal, state)));
    result_.valid = true;
    if (task_.metric) result_.metric = task_.metric->expression.evaluate(state.values, kUndefined, result_.makespan);
    return result_;
  }

 private:
  bool resolve_steps() {
    for (std::size_t i = 0; i < plan_.steps.size(); ++i) {
      const PlanStep& s = plan_.steps[i];
      const auto id = task_.find_action(s.action, s.args);
      if (!id) {
        fail(i, fmt::format("{} is not an action of this problem, or its static conditions never hold", s.signature()));
        return false;
      }
      const GroundAction& a = task_.actions[static_cast<std::size_t>(*id)];
      if (a.durative && !s.duration) {
        fail(i, fmt::format("{} is a durative action; the step needs a [duration]", s.signature()));
        return false;
      }
      if (!a.durative && s.duration) {
        fail(i, fmt::format("{} is instantaneous; the step cannot have a duration", s.signature()));
        return false;
      }
      if (a.durative && !(*s.duration >= 0.0)) {
        fail(i,
             fmt::format("{} has duration {}; a durative action needs one of 0 or more", s.signature(), *s.duration));
        return false;
      }
      ids_.push_back(*id);
    }
    return true;
  }

  // Times on a grid of 0.1 µs: an end computed as 13.002 + 10.000 is
  // 23.002000000000002 in floating point, and must be the same instant as
  // a start printed 23.002 (as VAL has it), not a moment after it.
  static double instant(double t) { return std::round(t * 1e7) / 1e7; }

  void build_happenings() {
    for (std::size_t i = 0; i < plan_.steps.size(); ++i) {
      happenings_.push_back(Happening{instant(plan_.steps[i].time), HappeningKind::Start, i});
      if (action_of(i).durative)
        happenings_.push_back(Happening{instant(plan_.steps[i].end()),
                                        *plan_.steps[i].duration == 0.0 ? HappeningKind::ZeroEnd : HappeningKind::End,
                                        i});
    }
    for (std::size_t i = 0; i < task_.timed_literals.size(); ++i)
      happenings_.push_back(Happening{instant(task_.timed_literals[i].time), HappeningKind::TimedLiteral, i});
    std::ranges::stable_sort(happenings_, [](const Happening& a, const Happening& b) {
      return a.time != b.time ? a.time < b.time : a.kind < b.kind;
    });
  }

  Footprint footprint(const Happening& h) const {
    if (h.kind == HappeningKind::TimedLiteral) return timed_literal_footprint(task_.timed_literals[h.index]);
    return h.kind == HappeningKind::Start ? start_footprint(task_, action_of(h.index))
                                          : end_footprint(task_, action_of(h.index));
  }

  std::string describe(const Happening& h) const {
    if (h.kind == HappeningKind::TimedLiteral) {
      const auto& t = task_.timed_literals[h.index];
      return fmt::format("the timed literal {}{} at {:.6f}", t.positive ? "" : "(not ",
                         task_.atom_names[static_cast<std::size_t>(t.atom)] + (t.positive ? "" : ")"), t.time);
    }
    return fmt::format("the {} of {} (line {}) at {:.6f}", h.kind == HappeningKind::Start ? "start" : "end",
                       plan_.steps[h.index].signature(), plan_.steps[h.index].line, h.time);
  }

  // Happenings closer than the tolerance are one instant to VAL; two of
  // them that interfere leave the outcome undefined. Exactly the tolerance
  // apart (as printed: 100.001 after 100) is apart, as VAL has it: OPTIC's
  // and POPF's plans, 0.001 s apart, pass `Validate -t 0.001`.
  bool check_mutex() {
    std::vector<Footprint> footprints;
    for (const auto& h : happenings_) footprints.push_back(footprint(h));
    for (std::size_t i = 0; i < happenings_.size(); ++i) {
      for (std::size_t j = i + 1; j < happenings_.size(); ++j) {
        const Happening& a = happenings_[i];
        const Happening& b = happenings_[j];
        if (b.time - a.time >= options_.tolerance - 1e-9) break;
        // A step's own start and end count too, as VAL has it: a flight of
        // duration 0 from a city to itself deletes its place at start and
        // adds it at end in one instant.
        if (a.kind == HappeningKind::TimedLiteral && b.kind == HappeningKind::TimedLiteral) continue;
        if (!interfere(footprints[i], footprints[j])) continue;
        const Happening& later = b.kind == HappeningKind::TimedLiteral ? a : b;
        fail(later.index, fmt::format("{} and {} interfere and are closer than the tolerance {} s", describe(a),
                                      describe(b), options_.tolerance));
        return false;
      }
    }
    return true;
  }

  bool happen(const Happening& h, State& state, std::vector<bool>& running) {
    if (h.kind == HappeningKind::TimedLiteral) {
      const auto& t = task_.timed_literals[h.index];
      state.atoms[static_cast<std::size_t>(t.atom)] = t.positive;
      task_.update_derived(state);
      return true;
    }
    const std::size_t i = h.index;
    const GroundAction& a = action_of(i);
    const PlanStep& s = plan_.steps[i];
    if (h.kind == HappeningKind::Start) {
      if (!a.at_start.holds(state, duration_of(i))) {
        fail(i, fmt::format("{} at {:.6f}: its condition {} is false", s.signature(), s.time,
                            task_.first_unmet(a.at_start, state, duration_of(i))));
        return false;
      }
      if (a.durative && a.duration_bounds) {
        const double least = a.duration_bounds->first.evaluate(state.values);
        const double greatest = a.duration_bounds->second.evaluate(state.values);
        if (std::isnan(least) || std::isnan(greatest)) {
          fail(i, fmt::format("{} at {:.6f}: a bound on its duration is undefined (an undefined fluent)", s.signature(),
                              s.time));
          return false;
        }
        if (*s.duration < least - options_.duration_tolerance || *s.duration > greatest + options_.duration_tolerance) {
          fail(i, fmt::format("{} at {:.6f}: its duration must be between {:.6f} and {:.6f}, but the plan gives {:.6f}",
                              s.signature(), s.time, least, greatest, *s.duration));
          return false;
        }
      } else if (a.durative) {
        const double expected = a.duration.evaluate(state.values);
        if (std::isnan(expected)) {
          fail(i, fmt::format("{} at {:.6f}: its duration is undefined (an undefined fluent)", s.signature(), s.time));
          return false;
        }
        if (std::abs(expected - *s.duration) > options_.duration_tolerance) {
          fail(i, fmt::format("{} at {:.6f}: its duration is {:.6f}, but the plan gives {:.6f}", s.signature(), s.time,
                              expected, *s.duration));
          result_.violation->expected_duration = expected;
          return false;
        }
      }
      if (!a.start_effects.apply(state, duration_of(i))) {
        fail(i, fmt::format("{} at {:.6f}: an effect reads an undefined fluent", s.signature(), s.time));
        return false;
      }
      task_.update_derived(state);
      running[i] = a.durative;
      return true;
    }
    running[i] = false;
    if (!a.at_end.holds(state, duration_of(i))) {
      fail(i, fmt::format("{} ending at {:.6f}: its end condition {} is false", s.signature(), s.end(),
                          task_.first_unmet(a.at_end, state, duration_of(i))));
      return false;
    }
    if (!a.end_effects.apply(state, duration_of(i))) {
      fail(i, fmt::format("{} ending at {:.6f}: an effect reads an undefined fluent", s.signature(), s.end()));
      return false;
    }
    task_.update_derived(state);
    return true;
  }

  const GroundAction& action_of(std::size_t step) const { return task_.actions[static_cast<std::size_t>(ids_[step])]; }
  double duration_of(std::size_t step) const { return plan_.steps[step].duration.value_or(0.0); }

  ValidationResult fail(std::size_t step, const std::string& message) {
    result_.valid = false;
    const bool of_a_step = step < plan_.steps.size();
    result_.violation = Violation{of_a_step ? plan_.steps[step].line : 0, message,
                                  of_a_step ? std::optional{step} : std::nullopt, std::nullopt};
    return result_;
  }

  ValidationResult fail_plan(const std::string& message) {
    result_.valid = false;
    result_.violation = Violation{0, message};
    return result_;
  }

  const GroundTask& task_;
  const Plan& plan_;
  ValidationOptions options_;
  std::vector<int> ids_;
  std::vector<Happening> happenings_;
  ValidationResult result_;
};

}  // namespace

ValidationResult validate(const GroundTask& task, const Plan& plan, const ValidationOptions& options) {
  return Validator(task, plan, options).run();
}

}  // namespace mba::pddl
