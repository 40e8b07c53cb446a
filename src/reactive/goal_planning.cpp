#include "reactive/goal_planning.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <ctime>

namespace mba::reactive {
namespace {

double cpu_now() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

std::string names(const std::vector<Goal>& goals) {
  std::string out;
  for (const auto& g : goals) out += fmt::format("{}{}", out.empty() ? "" : ", ", g.id);
  return out.empty() ? "none" : out;
}

}  // namespace

GoalPlan plan_for_goals(const pddl::Domain& domain, planner::Planner& planner, const GoalPlanningRequest& request,
                        std::stop_token stop) {
  GoalPlan out;
  const double cpu_start = cpu_now();
  std::vector<Goal> goals = request.goals;
  // One call; nullopt when the planner itself failed or was cancelled.
  const auto attempt = [&](const std::vector<Goal>& subset) -> std::optional<planner::PlanResult> {
    const pddl::Problem problem =
        planner::make_robot_problem(domain, request.world, request.now, to_robot_goals(subset));
    planner::PlanRequest call{&domain, &problem, request.time_limit, request.anytime, request.max_expansions};
    planner::PlanResult r = planner.plan(call, stop);
    ++out.calls;
    if (!r.has_plan()) ++out.failures;
    if (r.status == planner::PlanStatus::Cancelled) {
      out.cancelled = true;
      return std::nullopt;
    }
    if (r.status == planner::PlanStatus::Failed) {
      out.planner_failed = true;
      out.summary = r.message;
      return std::nullopt;
    }
    return r;
  };
  const auto adopt = [&](planner::PlanResult& r, std::vector<Goal> subset) {
    out.found = true;
    out.plan = std::move(*r.plan);
    out.makespan = r.makespan;
    out.kept = std::move(subset);
    out.summary = fmt::format("{} steps for {}, makespan {:.1f} s ({})", out.plan.steps.size(), names(out.kept),
                              out.makespan, planner::to_string(r.status));
  };
  const auto drop = [&](std::size_t index, std::string reason) {
    out.dropped.push_back({goals[index], std::move(reason)});
    goals.erase(goals.begin() + static_cast<std::ptrdiff_t>(index));
  };

  auto r = attempt(goals);
  if (r && r->has_plan()) adopt(*r, goals);
  if (!out.found && !out.planner_failed && !out.cancelled && request.drop_first) {
    const auto it = std::ranges::find(goals, *request.drop_first, &Goal::id);
    if (it != goals.end()) {
      drop(static_cast<std::size_t>(it - goals.begin()), request.drop_reason);
      if (goals.empty()) {
        out.found = true;
        out.summary = "no goal left";
      } else if (r = attempt(goals); r && r->has_plan()) {
        adopt(*r, goals);
      }
    }
  }
  while (!out.found && !out.planner_failed && !out.cancelled && !goals.empty()) {
    // The least valuable first; among equals, the latest requested.
    std::vector<std::size_t> order(goals.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::ranges::stable_sort(order, [&](std::size_t a, std::size_t b) {
      return goals[a].priority != goals[b].priority ? goals[a].priority < goals[b].priority : a > b;
    });
    bool mended = false;
    for (const std::size_t candidate : order) {
      std::vector<Goal> subset = goals;
      subset.erase(subset.begin() + static_cast<std::ptrdiff_t>(candidate));
      if (subset.empty()) break;
      r = attempt(subset);
      if (!r) break;
      if (r->has_plan()) {
        drop(candidate, fmt::format("it cannot be met together with {}", names(subset)));
        adopt(*r, subset);
        mended = true;
        break;
      }
    }
    if (mended || out.planner_failed || out.cancelled) break;
    drop(order.front(),
         goals.size() == 1 ? "no plan reaches it" : "it is the least valuable and no plan meets the others with it");
    if (goals.empty()) {
      out.found = true;
      out.summary = "no goal can be met";
    } else if (r = attempt(goals); r && r->has_plan()) {
      adopt(*r, goals);
    }
  }
  if (!out.found && out.summary.empty()) out.summary = out.cancelled ? "cancelled by a newer event" : "no plan";
  out.cpu_seconds = cpu_now() - cpu_start;
  return out;
}

}  // namespace mba::reactive
