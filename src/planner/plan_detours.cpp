// Skipping the detours of the best plan. A search that meets a deadline
// with time to spare is indifferent to what the agent does while it waits,
// but for what the metric charges (a few metres of (travelled)): a first
// plan, which no later phase improves, can send the robot to and fro
// between two places before its next task, and the robot would drive it.
// Each run of consecutive moves is replaced by one move from where the run
// starts to where it ends (none when it ends where it started), at the
// run's start; the steps after it keep their times. The validator decides
// each change, so a plan that needs the detour (a battery that the direct
// move would not keep above a reserve at its end) keeps it.
#include <algorithm>

#include "pddl/validator.hpp"
#include "planner/search_context.hpp"

namespace mba::planner {

// The place a move leaves: the place its start needs the agent at.
int SearchContext::move_origin(int action) const {
  const LocationGraph& places = *sequential_.locations();
  for (const auto& l : task_.actions[static_cast<std::size_t>(action)].at_start.literals)
    if (l.positive && places.place_of_atom(l.atom) >= 0) return places.place_of_atom(l.atom);
  return -1;
}

std::vector<int> SearchContext::moves_between(int from, int to) const {
  const LocationGraph& places = *sequential_.locations();
  std::vector<int> out;
  for (std::size_t a = 0; a < task_.actions.size(); ++a) {
    const int action = static_cast<int>(a);
    if (places.is_move(action) && places.move_destination(action) == to && move_origin(action) == from)
      out.push_back(action);
  }
  return out;
}

std::optional<pddl::ValidationResult> SearchContext::valid_no_dearer(pddl::Plan& trial, double best) const {
  const pddl::ValidationOptions checking{.tolerance = options_.tolerance};
  // The new move's duration is the domain's, and so is that of a step whose
  // duration depends on the state (a charge from more battery is shorter):
  // the validator says each, a step further on at each pass.
  for (std::size_t pass = 0; pass <= trial.steps.size(); ++pass) {
    pddl::ValidationResult check = pddl::validate(task_, trial, checking);
    if (check.valid) {
      if (objective_of(check) > best + 1e-9) return std::nullopt;
      return check;
    }
    const auto& v = check.violation;
    if (!v || !v->step || !v->expected_duration || *v->step >= trial.steps.size()) return std::nullopt;
    auto& duration = trial.steps[*v->step].duration;
    if (duration == *v->expected_duration) return std::nullopt;
    duration = *v->expected_duration;
  }
  return std::nullopt;
}

void SearchContext::skip_detours(std::stop_token stop, SearchOutcome& out) {
  if (!sequential_.locations() || !out.best) return;
  const LocationGraph& places = *sequential_.locations();
  pddl::Plan plan = *out.best;
  pddl::sort_by_time(plan);
  const auto move_of = [&](const pddl::PlanStep& s) -> std::optional<int> {
    const auto a = task_.find_action(s.action, s.args);
    if (a && places.is_move(*a)) return *a;
    return std::nullopt;
  };
  double best = out.best_objective;
  bool changed = false;
  // A run that cannot go straight is tried again from its next move on:
  // its tail may.
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const auto first = move_of(plan.steps[i]);
    if (!first) continue;
    std::size_t end = i + 1;  // the run of moves [i, end)
    std::optional<int> last = first;
    while (end < plan.steps.size())
      if (const auto m = move_of(plan.steps[end])) {
        last = m;
        ++end;
      } else {
        break;
      }
    if (end - i < 2 || budget_.must_stop(stop, out)) continue;
    const int from = move_origin(*first);
    const int to = places.move_destination(*last);
    const auto erase_run = [&](pddl::Plan& p) {
      p.steps.erase(p.steps.begin() + static_cast<std::ptrdiff_t>(i),
                    p.steps.begin() + static_cast<std::ptrdiff_t>(end));
    };
    std::vector<int> replacements = from == to ? std::vector<int>{-1} : moves_between(from, to);
    for (const int move : replacements) {
      pddl::Plan trial = plan;
      erase_run(trial);
      if (move >= 0) {
        // The first move's duration is a guess the validator mends.
        const auto& a = task_.actions[static_cast<std::size_t>(move)];
        trial.steps.insert(
            trial.steps.begin() + static_cast<std::ptrdiff_t>(i),
            {.time = plan.steps[i].time, .action = a.name, .args = a.args, .duration = plan.steps[i].duration});
      }
      const auto check = valid_no_dearer(trial, best);
      if (!check) continue;
      best = objective_of(*check);
      plan = std::move(trial);
      changed = true;
      break;
    }
  }
  if (changed && best < out.best_objective - 1e-9) publish(std::move(plan), best, out);
}

}  // namespace mba::planner
