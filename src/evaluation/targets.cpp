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
}

double share(int part, int whole) { return whole == 0 ? 1.0 : static_cast<double>(part) / whole; }

}  // namespace

Totals totals_of(const std::vector<CaseResult>& results) {
  Totals t;
  for (const auto& r : results) {
    ++t.scenarios;
    t.oracle_guards += r.scenario.oracle_guards;
    add(t.on, r.on, r.scenario.name);
    add(t.off, r.off, r.scenario.name);
  }
  return t;
}

Verdict check_targets(const std::vector<CaseResult>& results) {
  const Totals totals = totals_of(results);
  Verdict v;
  int short_deliveries = 0;
  int fewer_guards = 0;
  int fewer_deliveries = 0;
  int long_stands = 0;
  int collided = 0;
  for (const auto& r : results) {
    const std::string& name = r.scenario.name;
    if (r.on.deliveries_done < r.on.deliveries_total) {
      ++short_deliveries;
      v.violations.push_back({name, "not every delivery done with the planner",
                              fmt::format("{} of {}", r.on.deliveries_done, r.on.deliveries_total)});
    }
    if (r.on.guards_kept < r.off.guards_kept) {
      ++fewer_guards;
      v.violations.push_back(
          {name, "fewer Guards kept with the planner than without",
           fmt::format("on {}, off {} (oracle {})", r.on.guards_kept, r.off.guards_kept, r.scenario.oracle_guards)});
    }
    if (r.on.deliveries_done < r.off.deliveries_done) {
      ++fewer_deliveries;
      v.violations.push_back({name, "fewer deliveries done with the planner than without",
                              fmt::format("on {}, off {}", r.on.deliveries_done, r.off.deliveries_done)});
    }
    if (r.on.longest_standstill_s > kLongestStandstillS) {
      ++long_stands;
      v.violations.push_back({name, "stood still with work to do",
                              fmt::format("{:.0f} s from {:.0f} s (limit {:.0f} s)", r.on.longest_standstill_s,
                                          r.on.longest_standstill_at_s.value_or(0.0), kLongestStandstillS)});
    }
    if (r.on.collisions > 0) {
      ++collided;
      v.violations.push_back({name, "collisions with the planner", fmt::format("{}", r.on.collisions)});
    }
  }
  const double guard_share = share(totals.on.guards_kept, totals.oracle_guards);
  const bool guards_met = totals.on.guards_kept >= kGuardShareTarget * totals.oracle_guards;
  const std::string guard_numbers =
      fmt::format("{} of the oracle's {} ({:.1f} %, target {:.0f} %)", totals.on.guards_kept, totals.oracle_guards,
                  100.0 * guard_share, 100.0 * kGuardShareTarget);
  if (!guards_met) v.violations.insert(v.violations.begin(), {"all", "too few Guards kept on time", guard_numbers});
  const auto in = [](int n) { return n == 0 ? std::string{"in no scenario"} : fmt::format("in {} scenarios", n); };
  v.targets = {
      {"Guards kept >= 95 % of the oracle's", guards_met, guard_numbers},
      {"every delivery done", short_deliveries == 0,
       fmt::format("{} of {}; short {}", totals.on.deliveries_done, totals.on.deliveries_total, in(short_deliveries))},
      {"never fewer Guards kept than planner off", fewer_guards == 0,
       fmt::format("on {}, off {}; fewer {}", totals.on.guards_kept, totals.off.guards_kept, in(fewer_guards))},
      {"never fewer deliveries done than planner off", fewer_deliveries == 0,
       fmt::format("on {}, off {}; fewer {}", totals.on.deliveries_done, totals.off.deliveries_done,
                   in(fewer_deliveries))},
      {"no stand-still longer than 60 s", long_stands == 0,
       fmt::format("longest {:.0f} s{}; longer than 60 s {}", totals.on.longest_standstill_s,
                   totals.on.longest_standstill_in.empty() ? "" : " (" + totals.on.longest_standstill_in + ")",
                   in(long_stands))},
      {"no collision", collided == 0, fmt::format("{} collisions; {}", totals.on.collisions, in(collided))},
  };
  return v;
}

}  // namespace mba::evaluation
