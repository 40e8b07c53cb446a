// Compressing the best plan after a phase found it: each step moved to the
// earliest time at which the whole plan is still valid, as POPF and OPTIC
// lift a sequence of actions to a partial order and schedule it. Greedy
// search by actions (the general domains' first phase) finds plans that do
// one thing at a time; with many agents most of those steps need not wait
// for each other, and moving them earlier is where the makespan is won.
//
// A step may go to time 0 or just after another step's start or end (or a
// timed literal): the times at which what it needs can have become true.
// The validator decides each move, so a compressed plan is valid by
// construction, with the search's own separation between happenings. A
// duration that depends on the state is kept: where moving the step would
// change it, the validator refuses the move.
#include <algorithm>

#include "pddl/validator.hpp"
#include "planner/search_context.hpp"

namespace mba::planner {
namespace {

// Passes over the plan: a step moved early can free one after it.
constexpr int kPasses = 3;

}  // namespace

double SearchContext::objective_of(const pddl::ValidationResult& check) const {
  if (!task_.metric || !check.metric) return check.makespan;
  return task_.metric->minimize ? *check.metric : -*check.metric;
}

void SearchContext::compress(std::stop_token stop, SearchOutcome& out) {
  // Once per plan: a greedy phase compresses each plan it finds, and the
  // end of the phase would otherwise compress its last one again.
  if (!out.best || out.best->steps.size() < 2 || out.statistics.plans_found == compressed_plans_) return;
  compressed_plans_ = out.statistics.plans_found;
  const pddl::ValidationOptions checking{.tolerance = options_.tolerance};
  pddl::Plan plan = *out.best;
  pddl::sort_by_time(plan);
  const pddl::ValidationResult first = pddl::validate(task_, plan, checking);
  if (!first.valid) return;
  double best = objective_of(first);
  std::vector<double> moments;
  for (int pass = 0; pass < kPasses; ++pass) {
    bool moved = false;
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
      if (budget_.must_stop(stop, out)) return;
      moments.assign(1, 0.0);
      for (std::size_t j = 0; j < plan.steps.size(); ++j) {
        if (j == i) continue;
        moments.push_back(plan.steps[j].time + options_.epsilon);
        moments.push_back(plan.steps[j].end() + options_.epsilon);
      }
      for (const auto& t : task_.timed_literals) moments.push_back(t.time + options_.epsilon);
      std::ranges::sort(moments);
      const double now = plan.steps[i].time;
      for (const double t : moments) {
        if (t >= now - 1e-9) break;
        pddl::Plan trial = plan;
        trial.steps[i].time = t;
        pddl::sort_by_time(trial);
        const pddl::ValidationResult check = pddl::validate(task_, trial, checking);
        if (!check.valid || objective_of(check) > best + 1e-9) continue;
        best = objective_of(check);
        plan = std::move(trial);
        moved = true;
        break;
      }
      // The step's index may have changed with the sort; the steps after
      // it in time are still to come in this pass, or in the next.
    }
    if (!moved) break;
  }
  if (best < out.best_objective - 1e-9) {
    publish(std::move(plan), best, out);
    compressed_plans_ = out.statistics.plans_found;
  }
}

}  // namespace mba::planner
