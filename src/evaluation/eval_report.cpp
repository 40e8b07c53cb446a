#include "evaluation/eval_report.hpp"

#include <fmt/format.h>
#include <cmath>

#include "geometry/mission_time.hpp"

namespace mba::evaluation {

namespace {

std::string clock_time(double s) {
  const auto whole = static_cast<long long>(std::floor(s));
  if (whole < 3600) return format_mm_ss(at_seconds(static_cast<double>(whole)));
  return fmt::format("{}:{:02}:{:02}", whole / 3600, whole / 60 % 60, whole % 60);
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : ",") + i;
  return out;
}

nlohmann::json to_json(const RunTotals& t) {
  return {{"guards_kept", t.guards_kept},
          {"guards_total", t.guards_total},
          {"deliveries_done", t.deliveries_done},
          {"deliveries_total", t.deliveries_total},
          {"cancelled", t.cancelled},
          {"pending", t.pending},
          {"failed", t.failed},
          {"collisions", t.collisions},
          {"longest_standstill_s", t.longest_standstill_s},
          {"longest_standstill_in", t.longest_standstill_in},
          {"sim_time_s", t.sim_time_s},
          {"wall_time_s", t.wall_time_s},
          {"distance_m", t.distance_m},
          {"last_done_s", t.last_done_s},
          {"tasks_done", t.tasks_done},
          {"tasks_total", t.tasks_total},
          {"deadlines_kept", t.deadlines_kept},
          {"deadlines_total", t.deadlines_total},
          {"lowest_battery", t.lowest_battery},
          {"lowest_battery_in", t.lowest_battery_in},
          {"recharges", t.recharges},
          {"preempted", t.preempted},
          {"planner_calls", t.planner_calls},
          {"planner_cpu_s", t.planner_cpu_s},
          {"planner_longest_call_s", t.planner_longest_call_s}};
}

nlohmann::json to_json(const Totals& t) {
  return {{"scenarios", t.scenarios},
          {"oracle_guards", t.oracle_guards},
          {"guards_kept_within_oracle", t.on_guards_bounded},
          {"deliveries_lower_bound_s", t.deliveries_lower_bound_s},
          {"worse", t.worse},
          {"planner_on", to_json(t.on)},
          {"planner_off", to_json(t.off)}};
}

std::string percent(int part, int whole) {
  return whole == 0 ? std::string{"-"} : fmt::format("{:.1f} %", 100.0 * part / whole);
}

}  // namespace

std::vector<std::string> notes_of(const CaseResult& r) {
  std::vector<std::string> notes;
  if (is_worse(r)) notes.emplace_back(is_later(r) ? "later" : "worse");
  if (r.on.longest_standstill_s > kLongestStandstillS) notes.emplace_back("froze");
  if (r.on.cancelled > 0) notes.emplace_back("cancelled");
  if (r.on.deliveries_done < r.on.deliveries_total) notes.emplace_back("short");
  if (r.scenario.oracle_applies && r.on.guards_kept < r.scenario.oracle_guards) notes.emplace_back("below-oracle");
  return notes;
}

std::string results_table(const std::vector<CaseResult>& results) {
  std::string out;
  out += fmt::format("{:<22} {:<7} {:^13}  {:^13}  {:^9}  {:^9}  {:^11}  {:^7}  {:^15}  {:>6}  {}\n", "", "", "guards",
                     "deliveries", "cancelled", "pend/fail", "stand-still", "coll", "sim time", "wall", "");
  out += fmt::format(
      "{:<22} {:<7} {:>3} {:>4} {:>4}  {:>4} {:>4} {:>3}  {:>4} {:>4}  {:>4} {:>4}  {:>5} {:>5}  {:>3} {:>3}  "
      "{:>7} {:>7}  {:>6}  {}\n",
      "scenario", "map", "orc", "on", "off", "on", "off", "of", "on", "off", "on", "off", "on", "off", "on", "off",
      "on", "off", "s", "notes");
  for (const auto& r : results) {
    out += fmt::format(
        "{:<22} {:<7} {:>3} {:>4} {:>4}  {:>4} {:>4} {:>3}  {:>4} {:>4}  {:>4} {:>4}  {:>5.0f} {:>5.0f}  {:>3} {:>3}  "
        "{:>7} {:>7}  {:>6.1f}  {}\n",
        r.scenario.name, r.scenario.map, r.scenario.oracle_guards, r.on.guards_kept, r.off.guards_kept,
        r.on.deliveries_done, r.off.deliveries_done, r.scenario.deliveries_total, r.on.cancelled, r.off.cancelled,
        r.on.pending + r.on.failed, r.off.pending + r.off.failed, r.on.longest_standstill_s, r.off.longest_standstill_s,
        r.on.collisions, r.off.collisions, clock_time(r.on.sim_time_s), clock_time(r.off.sim_time_s),
        r.on.wall_time_s + r.off.wall_time_s, joined(notes_of(r)));
  }
  return out;
}

std::string totals_block(const Totals& t, const Verdict& verdict) {
  std::string out = fmt::format("totals over {} scenarios ({} runs)\n", t.scenarios, 2 * t.scenarios);
  const auto row = [&](const char* what, const std::string& on, const std::string& off) {
    out += fmt::format("  {:<22} {:<24} {}\n", what, on, off);
  };
  row("", "planner on", "planner off");
  row("Guards kept",
      fmt::format("{} of {} (oracle {} of {})", t.on.guards_kept, t.on.guards_total, t.on_guards_bounded,
                  t.oracle_guards),
      fmt::format("{} of {}", t.off.guards_kept, t.off.guards_total));
  row("deliveries done", fmt::format("{} of {}", t.on.deliveries_done, t.on.deliveries_total),
      fmt::format("{} of {}", t.off.deliveries_done, t.off.deliveries_total));
  row("cancelled", fmt::format("{}", t.on.cancelled), fmt::format("{}", t.off.cancelled));
  row("pending / failed", fmt::format("{} / {}", t.on.pending, t.on.failed),
      fmt::format("{} / {}", t.off.pending, t.off.failed));
  const auto stand = [](const RunTotals& r) {
    return r.longest_standstill_in.empty()
               ? std::string{"0 s"}
               : fmt::format("{:.0f} s ({})", r.longest_standstill_s, r.longest_standstill_in);
  };
  row("longest stand-still", stand(t.on), stand(t.off));
  row("collisions", fmt::format("{}", t.on.collisions), fmt::format("{}", t.off.collisions));
  row("sim time", clock_time(t.on.sim_time_s), clock_time(t.off.sim_time_s));
  row("wall time", fmt::format("{:.1f} s", t.on.wall_time_s), fmt::format("{:.1f} s", t.off.wall_time_s));
  row("distance driven", fmt::format("{:.0f} m", t.on.distance_m), fmt::format("{:.0f} m", t.off.distance_m));
  row("last tasks done (sum)", clock_time(t.on.last_done_s), clock_time(t.off.last_done_s));
  row("  deliveries' bound", clock_time(t.deliveries_lower_bound_s), "");
  row("tasks done", fmt::format("{} of {}", t.on.tasks_done, t.on.tasks_total),
      fmt::format("{} of {}", t.off.tasks_done, t.off.tasks_total));
  row("hard deadlines kept", fmt::format("{} of {}", t.on.deadlines_kept, t.on.deadlines_total),
      fmt::format("{} of {}", t.off.deadlines_kept, t.off.deadlines_total));
  row("lowest battery", fmt::format("{:.2f}", t.on.lowest_battery), fmt::format("{:.2f}", t.off.lowest_battery));
  row("Survive's recharges", fmt::format("{}", t.on.recharges), fmt::format("{}", t.off.recharges));
  row("  of a plan under way", fmt::format("{}", t.on.preempted), "");
  row("worse than planner off", fmt::format("{} scenarios", t.worse), "");
  row("planner calls",
      fmt::format("{}, {:.1f} s CPU, longest {:.2f} s", t.on.planner_calls, t.on.planner_cpu_s,
                  t.on.planner_longest_call_s),
      "");
  out += "targets (planner on)\n";
  for (const auto& target : verdict.targets)
    out += fmt::format("  {:<7} {}: {}\n", target.met ? "met" : "MISSED", target.name, target.detail);
  out += fmt::format("{}\n", verdict.violations.empty() ? std::string{"no violations"}
                                                        : fmt::format("violations ({})", verdict.violations.size()));
  for (const auto& v : verdict.violations) out += fmt::format("  {:<22} {}: {}\n", v.scenario, v.what, v.numbers);
  return out;
}

std::string families_block(const std::map<std::string, Totals>& families) {
  std::string out = "by family (planner on against off)\n";
  out += fmt::format("  {:<24} {:>4}  {:>17} {:>4}  {:>5}  {:>11}  {:>17}  {:>13}  {}\n", "family", "scen",
                     "Guards on/orc", "off", "worse", "deadl on/off", "last done on/off", "distance on/off",
                     "planner CPU a call, longest");
  for (const auto& [name, t] : families) {
    const double per_call = t.on.planner_calls == 0 ? 0.0 : t.on.planner_cpu_s / t.on.planner_calls;
    out += fmt::format(
        "  {:<24} {:>4}  {:>4}/{:<4} {:>7} {:>4}  {:>5}  {:>5}/{:<5}  {:>8}/{:<8}  {:>6.0f}/{:<6.0f}  {:.3f} s, {:.2f} "
        "s\n",
        name, t.scenarios, t.on.guards_kept, t.oracle_guards, percent(t.on_guards_bounded, t.oracle_guards),
        t.off.guards_kept, t.worse, t.on.deadlines_kept, t.off.deadlines_kept, clock_time(t.on.last_done_s),
        clock_time(t.off.last_done_s), t.on.distance_m, t.off.distance_m, per_call, t.on.planner_longest_call_s);
  }
  return out;
}

nlohmann::json results_json(const std::vector<CaseResult>& results, const Totals& totals, const Verdict& verdict) {
  auto cases = nlohmann::json::array();
  for (const auto& r : results) {
    const EvalCase& c = r.scenario;
    cases.push_back({{"name", c.name},
                     {"map", c.map},
                     {"family", c.family},
                     {"scenario", c.spec.file.generic_string()},
                     {"seed", c.seed.value_or(c.spec.seed)},
                     {"oracle",
                      {{"guards", c.guards_total},
                       {"keepable", c.oracle_guards},
                       {"chain", c.oracle_chain},
                       {"deliveries", c.deliveries_total},
                       {"deliveries_lower_bound_s", c.deliveries_lower_bound_s}}},
                     {"planner_on", to_json(r.on)},
                     {"planner_off", to_json(r.off)},
                     {"notes", notes_of(r)}});
  }
  auto targets = nlohmann::json::array();
  for (const auto& t : verdict.targets) targets.push_back({{"name", t.name}, {"met", t.met}, {"detail", t.detail}});
  auto violations = nlohmann::json::array();
  for (const auto& v : verdict.violations)
    violations.push_back({{"scenario", v.scenario}, {"what", v.what}, {"numbers", v.numbers}});
  auto families = nlohmann::json::object();
  for (const auto& [name, t] : totals_by_family(results)) families[name] = to_json(t);
  return {{"cases", cases},     {"totals", to_json(totals)}, {"families", families},
          {"targets", targets}, {"violations", violations},  {"met", verdict.met()}};
}

}  // namespace mba::evaluation
