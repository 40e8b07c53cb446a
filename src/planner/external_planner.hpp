#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "planner/planner.hpp"

namespace mba::planner {

// How to call a PDDL planner installed on the machine. `{domain}`,
// `{problem}` and `{plan}` in the command are replaced by files in a fresh
// working directory; the planner may print its plans on stdout or write them
// to {plan} (or {plan}.1, {plan}.2, ... as anytime planners do).
struct ExternalPlannerConfig {
  std::string command;
  std::string name = "external";
};

// The conventions of well-known planners, by name: "popf", "optic",
// "lpg-td", "tfd". Empty when the name is unknown.
std::optional<ExternalPlannerConfig> external_preset(std::string_view name);
std::string external_preset_names();  // "popf, optic, lpg-td, tfd"

// An external planner as a black box. Whatever it does — crash, hang, print
// garbage, print a wrong plan — the call returns a result: plans are parsed
// and validated before any is returned, and the best valid one wins.
class ExternalPlanner : public Planner {
 public:
  explicit ExternalPlanner(ExternalPlannerConfig config);
  [[nodiscard]] std::string name() const override { return config_.name; }
  PlanResult plan(const PlanRequest& request, std::stop_token stop) override;

 private:
  ExternalPlannerConfig config_;
};

}  // namespace mba::planner
