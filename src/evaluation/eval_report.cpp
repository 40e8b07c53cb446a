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
          {"wall_time_s", t.wall_time_s}};
}

}  // namespace

std::vector<std::string> notes_of(const CaseResult& r) {
  std::vector<std::string> notes;
  if (r.on.guards_kept < r.off.guards_kept || r.on.deliveries_done < r.off.deliveries_done) notes.emplace_back("worse");
  if (r.on.longest_standstill_s > kLongestStandstillS) notes.emplace_back("froze");
  if (r.on.cancelled > 0) notes.emplace_back("cancelled");
  if (r.on.deliveries_done < r.on.deliveries_total) notes.emplace_back("short");
  if (r.on.guards_kept < r.scenario.oracle_guards) notes.emplace_back("below-oracle");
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
  row("Guards kept", fmt::format("{} of {} (oracle {})", t.on.guards_kept, t.on.guards_total, t.oracle_guards),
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
  out += "targets (planner on)\n";
  for (const auto& target : verdict.targets)
    out += fmt::format("  {:<7} {}: {}\n", target.met ? "met" : "MISSED", target.name, target.detail);
  out += fmt::format("{}\n", verdict.violations.empty() ? std::string{"no violations"}
                                                        : fmt::format("violations ({})", verdict.violations.size()));
  for (const auto& v : verdict.violations) out += fmt::format("  {:<22} {}: {}\n", v.scenario, v.what, v.numbers);
  return out;
}

nlohmann::json results_json(const std::vector<CaseResult>& results, const Totals& totals, const Verdict& verdict) {
  auto cases = nlohmann::json::array();
  for (const auto& r : results) {
    const EvalCase& c = r.scenario;
    cases.push_back({{"name", c.name},
                     {"map", c.map},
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
  return {{"cases", cases},
          {"totals",
           {{"scenarios", totals.scenarios},
            {"oracle_guards", totals.oracle_guards},
            {"planner_on", to_json(totals.on)},
            {"planner_off", to_json(totals.off)}}},
          {"targets", targets},
          {"violations", violations},
          {"met", verdict.met()}};
}

}  // namespace mba::evaluation
