#include "evaluation/targets.hpp"

#include <fmt/format.h>

namespace mba::evaluation {

namespace {

void add(RunTotals& sum, const RunTally& t, const std::string& scenario) {
  sum.guards_kept += t.guards_kept;
  sum.guards_total += t.guards_total;
  sum.deliveries_done += t.deliveries_done;
  sum.deliveries_total += t.deliveries_total;
  sum.cancelled += t.cancelled;
  sum.pending += t.pending;
  sum.failed += t.failed;
  sum.collisions += t.collisions;
  if (t.longest_standstill_s > sum.longest_standstill_s) {
    sum.longest_standstill_s = t.longest_standstill_s;
    sum.longest_standstill_in = scenario;
  }
  sum.sim_time_s += t.sim_time_s;
  sum.wall_time_s += t.wall_time_s;
  sum.distance_m += t.distance_m;
  sum.last_done_s += t.last_done_s;
  sum.tasks_done += t.tasks_done;
  sum.tasks_total += t.tasks_total;
  sum.deadlines_kept += t.deadlines_kept;
  sum.deadlines_total += t.deadlines_total;
  if (t.lowest_battery < sum.lowest_battery) {
    sum.lowest_battery = t.lowest_battery;
    sum.lowest_battery_in = scenario;
  }
  sum.recharges += t.recharges;
  sum.preempted += t.preempted;
  sum.planner_calls += t.planner_calls;
  sum.planner_cpu_s += t.planner_cpu_s;
  sum.planner_longest_call_s = std::max(sum.planner_longest_call_s, t.planner_longest_call_s);
}

double share(int part, int whole) { return whole == 0 ? 1.0 : static_cast<double>(part) / whole; }

// How many scenarios miss each target, each miss written to `out`.
struct Misses {
  int short_deliveries = 0;
  int fewer_guards = 0;
  int fewer_deliveries = 0;
  int long_stands = 0;
  int collided = 0;
  int later = 0;
  int flat = 0;
  int preempted = 0;
};

Misses note_misses(const std::vector<CaseResult>& results, std::vector<Violation>& out) {
  Misses n;
  for (const auto& r : results) {
    const std::string& name = r.scenario.name;
    if (r.on.deliveries_done < r.on.deliveries_total) {
      ++n.short_deliveries;
      out.push_back({name, "not every delivery done with the planner",
                     fmt::format("{} of {}", r.on.deliveries_done, r.on.deliveries_total)});
    }
    if (r.on.deadlines_kept < r.off.deadlines_kept) {
      ++n.fewer_guards;
      out.push_back({name, "fewer hard deadlines (Guards, talks, desks) kept with the planner than without",
                     fmt::format("on {}, off {} (Guards on {}, off {}, oracle {})", r.on.deadlines_kept,
                                 r.off.deadlines_kept, r.on.guards_kept, r.off.guards_kept, r.scenario.oracle_guards)});
    }
    if (r.on.deliveries_done < r.off.deliveries_done) {
      ++n.fewer_deliveries;
      out.push_back({name, "fewer deliveries done with the planner than without",
                     fmt::format("on {}, off {}", r.on.deliveries_done, r.off.deliveries_done)});
    }
    if (r.on.longest_standstill_s > kLongestStandstillS) {
      ++n.long_stands;
      out.push_back({name, "stood still with work to do",
                     fmt::format("{:.0f} s from {:.0f} s (limit {:.0f} s)", r.on.longest_standstill_s,
                                 r.on.longest_standstill_at_s.value_or(0.0), kLongestStandstillS)});
    }
    if (r.on.lowest_battery < kLowestBattery) {
      ++n.flat;
      out.push_back(
          {name, "the battery ran down with the planner",
           fmt::format("lowest {:.2f} (without the planner {:.2f})", r.on.lowest_battery, r.off.lowest_battery)});
    }
    if (r.on.preempted > 0) {
      ++n.preempted;
      out.push_back({name, "Survive had to take the robot away from a plan to recharge",
                     fmt::format("{} times (lowest battery {:.2f})", r.on.preempted, r.on.lowest_battery)});
    }
    if (is_later(r)) {
      ++n.later;
      out.push_back({name, "as many Guards, but done more than 10 % later with the planner",
                     fmt::format("last task at {:.0f} s, planner off {:.0f} s", r.on.last_done_s, r.off.last_done_s)});
    }
    if (r.on.tasks_done < r.off.tasks_done) {
      out.push_back({name, "fewer tasks done with the planner than without",
                     fmt::format("on {}, off {}", r.on.tasks_done, r.off.tasks_done)});
    }
    if (r.on.collisions > 0) {
      ++n.collided;
      out.push_back({name, "collisions with the planner", fmt::format("{}", r.on.collisions)});
    }
  }
  return n;
}

}  // namespace

bool is_later(const CaseResult& r) {
  // More done may take longer.
  return r.on.deadlines_kept == r.off.deadlines_kept && r.on.tasks_done <= r.off.tasks_done &&
         r.on.last_done_s > kLaterShare * r.off.last_done_s + 1e-6;
}

bool is_worse(const CaseResult& r) {
  return r.on.deadlines_kept < r.off.deadlines_kept || r.on.deliveries_done < r.off.deliveries_done ||
         r.on.tasks_done < r.off.tasks_done || is_later(r);
}

Totals totals_of(const std::vector<CaseResult>& results) {
  Totals t;
  for (const auto& r : results) {
    ++t.scenarios;
    if (r.scenario.oracle_applies) {
      t.oracle_guards += r.scenario.oracle_guards;
      t.on_guards_bounded += r.on.guards_kept;
    }
    t.deliveries_lower_bound_s += r.scenario.deliveries_lower_bound_s;
    t.worse += is_worse(r) ? 1 : 0;
    add(t.on, r.on, r.scenario.name);
    add(t.off, r.off, r.scenario.name);
  }
  return t;
}

std::map<std::string, Totals> totals_by_family(const std::vector<CaseResult>& results) {
  std::map<std::string, std::vector<CaseResult>> by;
  for (const auto& r : results) by[r.scenario.family].push_back(r);
  std::map<std::string, Totals> out;
  for (const auto& [family, rs] : by) out[family] = totals_of(rs);
  return out;
}

Verdict check_targets(const std::vector<CaseResult>& results) {
  const Totals totals = totals_of(results);
  Verdict v;
  const Misses n = note_misses(results, v.violations);
  const double guard_share = share(totals.on_guards_bounded, totals.oracle_guards);
  const bool guards_met = totals.on_guards_bounded >= kGuardShareTarget * totals.oracle_guards;
  const std::string guard_numbers =
      fmt::format("{} of the oracle's {} ({:.1f} %, target {:.0f} %)", totals.on_guards_bounded, totals.oracle_guards,
                  100.0 * guard_share, 100.0 * kGuardShareTarget);
  if (!guards_met) v.violations.insert(v.violations.begin(), {"all", "too few Guards kept on time", guard_numbers});
  const auto in = [](int count) {
    return count == 0 ? std::string{"in no scenario"} : fmt::format("in {} scenarios", count);
  };
  v.targets = {
      {"Guards kept >= 97 % of the oracle's", guards_met, guard_numbers},
      {"every delivery done", n.short_deliveries == 0,
       fmt::format("{} of {}; short {}", totals.on.deliveries_done, totals.on.deliveries_total,
                   in(n.short_deliveries))},
      {"never fewer Guards (or other hard deadlines) kept than planner off", n.fewer_guards == 0,
       fmt::format("Guards on {}, off {}; hard deadlines on {}, off {}; fewer {}", totals.on.guards_kept,
                   totals.off.guards_kept, totals.on.deadlines_kept, totals.off.deadlines_kept, in(n.fewer_guards))},
      {"never fewer deliveries done than planner off", n.fewer_deliveries == 0,
       fmt::format("on {}, off {}; fewer {}", totals.on.deliveries_done, totals.off.deliveries_done,
                   in(n.fewer_deliveries))},
      {"no stand-still longer than 60 s", n.long_stands == 0,
       fmt::format("longest {:.0f} s{}; longer than 60 s {}", totals.on.longest_standstill_s,
                   totals.on.longest_standstill_in.empty() ? "" : " (" + totals.on.longest_standstill_in + ")",
                   in(n.long_stands))},
      {"no collision", n.collided == 0, fmt::format("{} collisions; {}", totals.on.collisions, in(n.collided))},
      {"never more than 10 % later than planner off with as many Guards kept", n.later == 0,
       fmt::format("last tasks at {:.0f} s in all, planner off {:.0f} s; later {}", totals.on.last_done_s,
                   totals.off.last_done_s, in(n.later))},
      {"not one scenario worse than planner off", totals.worse == 0, fmt::format("worse {}", in(totals.worse))},
      {"the battery never below 5 %", n.flat == 0,
       fmt::format("lowest {:.2f}{}; below {}", totals.on.lowest_battery,
                   totals.on.lowest_battery_in.empty() ? "" : " (" + totals.on.lowest_battery_in + ")", in(n.flat))},
      {"no plan lets the battery down to Survive's threshold", n.preempted == 0,
       fmt::format("Survive took the robot from a plan {} times; {} (it asked for {} recharges in all, "
                   "{} without the planner)",
                   totals.on.preempted, in(n.preempted), totals.on.recharges, totals.off.recharges)},
  };
  return v;
}

}  // namespace mba::evaluation
