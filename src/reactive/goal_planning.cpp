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

bool has_deadline(const Goal& g) { return std::holds_alternative<planner::GuardGoal>(g.what); }

// Beyond this many Guards, the sets to keep are not all tried: one is
// dropped at a time, the least valuable first.
constexpr std::size_t kExhaustiveGuards = 6;

// The sets of Guards to try keeping, best first: the highest sum of
// priorities, then the most Guards, then the set that frees the robot
// soonest (its last Guard's end earliest: as in interval scheduling, it
// leaves the most room for what is requested next), then those requested
// earliest. Each is a bit mask over `guards`; the full set and the empty one
// are left out.
std::vector<unsigned> keep_orders(const std::vector<Goal>& guards) {
  const unsigned full = (1U << guards.size()) - 1U;
  std::vector<unsigned> masks;
  for (unsigned m = 1; m < full; ++m) masks.push_back(m);
  const auto value = [&](unsigned m) {
    double v = 0.0;
    for (std::size_t i = 0; i < guards.size(); ++i)
      if ((m >> i & 1U) != 0U) v += guards[i].priority;
    return v;
  };
  const auto frees_at = [&](unsigned m) {
    double end = 0.0;
    for (std::size_t i = 0; i < guards.size(); ++i)
      if ((m >> i & 1U) != 0U) end = std::max(end, std::get<planner::GuardGoal>(guards[i].what).latest_end);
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
  planner::RobotWorld fast = request.world;
  if (request.top_speed && *request.top_speed > fast.speed) fast.speed = *request.top_speed;
  const bool has_fast = fast.speed > request.world.speed;
  // One call; nullopt when the planner itself failed or was cancelled.
  const auto attempt = [&](const planner::RobotWorld& world,
                           const std::vector<Goal>& subset) -> std::optional<planner::PlanResult> {
    const pddl::Problem problem = planner::make_robot_problem(domain, world, request.now, to_robot_goals(subset));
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
    if (auto r = attempt(request.world, subset); r && r->has_plan()) {
      adopt(*r, subset, false);
    } else if (!gave_up() && has_fast) {
      if (r = attempt(fast, subset); r && r->has_plan()) adopt(*r, subset, true);
    }
    return out.found;
  };
  const auto speed_note = has_fast ? std::string{" even at the robot's top speed"} : std::string{};

  if (try_both(request.goals) || gave_up()) return finish();
  std::vector<Goal> deliveries;
  std::vector<Goal> guards;
  for (const Goal& g : request.goals) (has_deadline(g) ? guards : deliveries).push_back(g);
  // Only Guards can be out of reach; without them there must be a plan.
  const auto stuck = [&] {
    out.stuck = true;
    out.summary = fmt::format("no plan for {}, which have no deadline: the state or the planner is at fault",
                              deliveries.empty() ? "the Guards" : names(deliveries));
    return finish();
  };
  if (guards.empty()) return stuck();
  // The deliveries and `kept`, in the order the goals came.
  const auto with = [&](const std::vector<Goal>& kept) {
    std::vector<Goal> subset;
    for (const Goal& g : request.goals)
      if (!has_deadline(g) || std::ranges::find(kept, g.id, &Goal::id) != kept.end()) subset.push_back(g);
    return subset;
  };
  const auto drop = [&](const Goal& g, std::string reason) { out.dropped.push_back({g, std::move(reason)}); };
  if (request.drop_first) {
    const auto it = std::ranges::find(guards, *request.drop_first, &Goal::id);
    if (it != guards.end()) {
      drop(*it, request.drop_reason);
      guards.erase(it);
      if (try_both(with(guards)) || gave_up()) return finish();
    }
  }
  if (!deliveries.empty()) {
    const auto r = attempt(fast, deliveries);
    if (gave_up()) return finish();
    if (!r->has_plan()) {
      out.dropped.clear();  // the Guards are not what stands in the way
      return stuck();
    }
  }
  if (guards.size() <= kExhaustiveGuards) {
    for (const unsigned mask : keep_orders(guards)) {
      std::vector<Goal> kept;
      std::vector<Goal> left;
      for (std::size_t i = 0; i < guards.size(); ++i) ((mask >> i & 1U) != 0U ? kept : left).push_back(guards[i]);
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
    while (guards.size() > 1) {
      std::size_t least = guards.size() - 1;
      for (std::size_t i = guards.size(); i-- > 0;)
        if (guards[i].priority < guards[least].priority) least = i;
      const Goal g = guards[least];
      guards.erase(guards.begin() + static_cast<std::ptrdiff_t>(least));
      drop(g, fmt::format("it is among the least valuable and no plan meets the others with it{}", speed_note));
      if (try_both(with(guards)) || gave_up()) return finish();
    }
  }
  // No Guard can be kept with the deliveries.
  for (const Goal& g : guards) drop(g, fmt::format("no plan reaches it{}", speed_note));
  if (try_both(deliveries) && deliveries.empty()) out.summary = "no goal can be met";
  return finish();
}

}  // namespace mba::reactive
