#include "planner/builtin_planner.hpp"

#include <fmt/format.h>

#include "pddl/ground_task.hpp"
#include "pddl/validator.hpp"

namespace mba::planner {

namespace {

// Why the search left no plan. Only a search that covered the whole space
// may call a problem unsolvable; a schedule of incomplete phases (beams)
// that ends without a plan has merely not found one, nor has one that tried
// only the bounds of durations chosen from inequalities.
void explain_no_plan(const SearchOutcome& outcome, const pddl::GroundTask& task, std::chrono::milliseconds time_limit,
                     PlanResult& result) {
  const bool proof = outcome.exhausted && !task.durations_at_bounds_only;
  result.status = outcome.cancelled ? PlanStatus::Cancelled : proof ? PlanStatus::Unsolvable : PlanStatus::NoPlanInTime;
  result.message =
      outcome.cancelled   ? "cancelled before a plan was found"
      : proof             ? "the search space is exhausted: no plan exists"
      : outcome.exhausted ? "no plan found: the search tried durations given by inequalities at their bounds only"
      : outcome.timed_out
          ? fmt::format("no plan within {} ms or {} expanded states", time_limit.count(), outcome.statistics.expanded)
          : "the search phases ended without a plan (none of them complete)";
}

// The plan as it will be printed, checked so, so that a printed plan
// validates too. Times on the print grid can break a plan whose numbers
// sit on a bound (IPC 2002 rovers: a rover recharged to exactly the 80 its
// next recharge allows, by a duration rounded up): then the best earlier
// plan (`found`, in the order found) that validates as printed is the answer.
void take_printable_plan(const pddl::GroundTask& task, const SearchOutcome& outcome,
                         const std::vector<pddl::Plan>& found, double tolerance, PlanResult& result) {
  std::vector<const pddl::Plan*> candidates{&*outcome.best};
  for (auto it = found.rbegin(); it != found.rend(); ++it) candidates.push_back(&*it);
  pddl::Plan plan;
  pddl::ValidationResult check;
  std::string first_problem;
  bool is_best = true;
  for (const pddl::Plan* candidate : candidates) {
    plan = pddl::on_print_grid(*candidate);
    check = pddl::validate(task, plan, pddl::ValidationOptions{.tolerance = tolerance});
    if (check.valid) break;
    if (first_problem.empty()) first_problem = check.describe();
    is_best = false;
  }
  if (!check.valid) {
    result.status = PlanStatus::Failed;
    result.message = "the built-in planner produced a plan that does not validate: " + first_problem;
    return;
  }
  if (!is_best)
    result.message =
        "the best plan found does not validate as printed (" + first_problem + "): the best earlier one that does";
  result.status = outcome.proven_optimal && is_best ? PlanStatus::SolvedOptimal : PlanStatus::Solved;
  result.plan = plan;
  result.makespan = check.makespan;
  result.metric = check.metric;
  result.separation = tolerance;
}

}  // namespace

PlanResult BuiltinPlanner::plan(const PlanRequest& request, std::stop_token stop) {
  PlanResult result;
  if (request.domain == nullptr || request.problem == nullptr) {
    result.message = "no domain or problem given";
    return result;
  }
  // The time limit covers grounding as well as the search.
  const auto deadline = std::chrono::steady_clock::now() + request.time_limit;
  pddl::GroundTask task;
  try {
    task = pddl::ground(*request.domain, *request.problem, {.deadline = deadline, .stop = stop});
  } catch (const pddl::GroundingStopped& e) {
    result.status = e.cancelled ? PlanStatus::Cancelled : PlanStatus::NoPlanInTime;
    result.message = e.cancelled ? "cancelled while grounding"
                                 : fmt::format("no plan within {} ms: the problem was still being grounded",
                                               request.time_limit.count());
    return result;
  }
  task.remove_unreachable_actions();
  SearchOptions options = options_;
  options.anytime = request.anytime;
  options.spent_states = spent_states_.get();
  options.deadline = deadline;
  if (request.max_expansions > 0) options.max_expansions = request.max_expansions;
  // Every improvement, in order: the best may fail as printed where an
  // earlier one does not.
  std::vector<pddl::Plan> found;
  options.on_plan = [&found, report = options_.on_plan](const pddl::Plan& p, double objective) {
    found.push_back(p);
    if (report) report(p, objective);
  };
  TemporalSearch search(task, options);
  const SearchOutcome outcome = search.run(stop);
  result.statistics = outcome.statistics;
  if (!outcome.best) {
    explain_no_plan(outcome, task, request.time_limit, result);
    return result;
  }
  take_printable_plan(task, outcome, found, options.tolerance, result);
  return result;
}

}  // namespace mba::planner
