#include "reactive/goal_planning.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <ctime>

namespace mba::reactive {
namespace {

double cpu_now() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

std::string names(const std::vector<Goal>& goals) {
  std::string out;
  for (const auto& g : goals) out += fmt::format("{}{}", out.empty() ? "" : ", ", g.id);
  return out.empty() ? "none" : out;
}

bool has_deadline(const Goal& g) { return g.deadline.has_value(); }

// Beyond this many goals with a deadline, the sets to keep are not all tried: one is
// dropped at a time, the least valuable first.
constexpr std::size_t kExhaustiveTimed = 6;

// The sets of goals with a deadline to try keeping, best first: the highest sum of
// priorities, then the most goals, then the set that frees the robot
// soonest (its last deadline earliest: as in interval scheduling, it
// leaves the most room for what is requested next), then those requested
// earliest. Each is a bit mask over `timed`; the full set and the empty one
// are left out.
std::vector<unsigned> keep_orders(const std::vector<Goal>& timed) {
  const unsigned full = (1U << timed.size()) - 1U;
  std::vector<unsigned> masks;
  for (unsigned m = 1; m < full; ++m) masks.push_back(m);
  const auto value = [&](unsigned m) {
    double v = 0.0;
    for (std::size_t i = 0; i < timed.size(); ++i)
      if ((m >> i & 1U) != 0U) v += timed[i].priority;
    return v;
  };
  const auto frees_at = [&](unsigned m) {
    double end = 0.0;
    for (std::size_t i = 0; i < timed.size(); ++i)
      if ((m >> i & 1U) != 0U) end = std::max(end, *timed[i].deadline);
    return end;
  };
  // Earliest requested first: the mask whose lowest differing bit is set.
  const auto earlier = [](unsigned a, unsigned b) {
    const unsigned differ = a ^ b;
    return differ != 0U && (a & (differ & (~differ + 1U))) != 0U;
  };
  std::ranges::stable_sort(masks, [&](unsigned a, unsigned b) {
    const double va = value(a);
    const double vb = value(b);
    if (va != vb) return va > vb;
    if (std::popcount(a) != std::popcount(b)) return std::popcount(a) > std::popcount(b);
    if (frees_at(a) != frees_at(b)) return frees_at(a) < frees_at(b);
    return earlier(a, b);
  });
  return masks;
}

}  // namespace

GoalPlan plan_for_goals(const pddl::Domain& domain, planner::Planner& planner, const GoalPlanningRequest& request,
                        std::stop_token stop) {
  GoalPlan out;
  const double cpu_start = cpu_now();
  const bool has_fast = !request.at_top_speed && !request.now.at_top_speed.empty();
  // One call; nullopt when the planner itself failed or was cancelled.
  const auto attempt = [&](bool fast, const std::vector<Goal>& subset) -> std::optional<planner::PlanResult> {
    const pddl::Problem problem = make_problem(domain, request.now, subset, fast || request.at_top_speed);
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
  const auto adopt = [&](planner::PlanResult& r, std::vector<Goal> subset, bool at_top_speed) {
    out.found = true;
    out.at_top_speed = at_top_speed;
    out.plan = std::move(*r.plan);
    out.makespan = r.makespan;
    out.kept = std::move(subset);
    out.summary = fmt::format("{} steps for {}, makespan {:.1f} s ({}{})", out.plan.steps.size(), names(out.kept),
                              out.makespan, planner::to_string(r.status), at_top_speed ? ", at top speed" : "");
  };
  const auto gave_up = [&] { return out.planner_failed || out.cancelled; };
  const auto finish = [&] {
    if (!out.found && out.summary.empty()) out.summary = out.cancelled ? "cancelled by a newer event" : "no plan";
    out.cpu_seconds = cpu_now() - cpu_start;
    return out;
  };
  // The plan for `subset`: at the average speed, else at the top speed.
  const auto try_both = [&](const std::vector<Goal>& subset) {
    if (subset.empty()) {
      out.found = true;
      out.summary = "no goal left";
      return true;
    }
    if (auto r = attempt(false, subset); r && r->has_plan()) {
      adopt(*r, subset, false);
    } else if (!gave_up() && has_fast) {
      if (r = attempt(true, subset); r && r->has_plan()) adopt(*r, subset, true);
    }
    return out.found;
  };
  const auto speed_note = has_fast ? std::string{" even at the robot's top speed"} : std::string{};

  if (try_both(request.goals) || gave_up()) return finish();
  std::vector<Goal> patient;
  std::vector<Goal> timed;
  for (const Goal& g : request.goals) (has_deadline(g) ? timed : patient).push_back(g);
  // Only goals with a deadline can be out of reach; without them there must be a plan.
  const auto stuck = [&] {
    out.stuck = true;
    out.summary = fmt::format("no plan for {}, which have no deadline: the state or the planner is at fault",
                              patient.empty() ? "the goals with a deadline" : names(patient));
    return finish();
  };
  if (timed.empty()) return stuck();
  // The goals without a deadline and `kept`, in the order the goals came.
  const auto with = [&](const std::vector<Goal>& kept) {
    std::vector<Goal> subset;
    for (const Goal& g : request.goals)
      if (!has_deadline(g) || std::ranges::find(kept, g.id, &Goal::id) != kept.end()) subset.push_back(g);
    return subset;
  };
  const auto drop = [&](const Goal& g, std::string reason) { out.dropped.push_back({g, std::move(reason)}); };
  if (request.drop_first) {
    const auto it = std::ranges::find(timed, *request.drop_first, &Goal::id);
    if (it != timed.end()) {
      drop(*it, request.drop_reason);
      timed.erase(it);
      if (try_both(with(timed)) || gave_up()) return finish();
    }
  }
  if (!patient.empty()) {
    const auto r = attempt(has_fast, patient);
    if (gave_up()) return finish();
    if (!r->has_plan()) {
      out.dropped.clear();  // the goals with a deadline are not what stands in the way
      return stuck();
    }
  }
  if (timed.size() <= kExhaustiveTimed) {
    for (const unsigned mask : keep_orders(timed)) {
      std::vector<Goal> kept;
      std::vector<Goal> left;
      for (std::size_t i = 0; i < timed.size(); ++i) ((mask >> i & 1U) != 0U ? kept : left).push_back(timed[i]);
      const std::vector<Goal> subset = with(kept);
      if (!try_both(subset)) {
        if (gave_up()) return finish();
        continue;
      }
      for (const Goal& g : left) drop(g, fmt::format("it cannot be met together with {}{}", names(subset), speed_note));
      return finish();
    }
  } else {
    // The least valuable first; among equals, the latest requested.
    while (timed.size() > 1) {
      std::size_t least = timed.size() - 1;
      for (std::size_t i = timed.size(); i-- > 0;)
        if (timed[i].priority < timed[least].priority) least = i;
      const Goal g = timed[least];
      timed.erase(timed.begin() + static_cast<std::ptrdiff_t>(least));
      drop(g, fmt::format("it is among the least valuable and no plan meets the others with it{}", speed_note));
      if (try_both(with(timed)) || gave_up()) return finish();
    }
  }
  // No goal with a deadline can be kept with the others.
  for (const Goal& g : timed) drop(g, fmt::format("no plan reaches it{}", speed_note));
  if (try_both(patient) && patient.empty()) out.summary = "no goal can be met";
  return finish();
}

}  // namespace mba::reactive
