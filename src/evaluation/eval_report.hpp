#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "evaluation/targets.hpp"

namespace mba::evaluation {

// What stands out in a scenario's planner-on run: "worse" (fewer Guards or
// deliveries than planner off), "froze" (a stand-still over 60 s),
// "cancelled", "short" (deliveries left), "below-oracle"; empty when none.
[[nodiscard]] std::vector<std::string> notes_of(const CaseResult& result);

// One row per scenario (oracle, Guards, deliveries, cancelled, pending and
// failed, longest stand-still, collisions and sim time, each with the
// planner on and off; wall time; notes), with a header.
[[nodiscard]] std::string results_table(const std::vector<CaseResult>& results);

// The totals, each target and whether it is met, and the violations.
[[nodiscard]] std::string totals_block(const Totals& totals, const Verdict& verdict);
// A row per family: Guards kept against the bound, scenarios worse than
// planner off, when the last tasks were done, the distance driven.
[[nodiscard]] std::string families_block(const std::map<std::string, Totals>& families);

// All of it, for eval.json.
[[nodiscard]] nlohmann::json results_json(const std::vector<CaseResult>& results, const Totals& totals,
                                          const Verdict& verdict);

}  // namespace mba::evaluation
