#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planner/planner.hpp"

namespace mba::planner {

// How to call a PDDL planner installed on the machine. `{domain}`,
// `{problem}` and `{plan}` in the command are replaced by files in a fresh
// working directory; the planner may print its plans on stdout or write them
// to {plan} (or {plan}.1, {plan}.2, ... as anytime planners do).
struct ExternalPlannerConfig {
  std::string command;
  std::string name = "external";
  // The gap its plans keep between happenings that interfere: they are
  // validated with this tolerance, as VAL is run with -t.
  double separation = 0.01;
  // Whether it reads negative conditions; if not (OPTIC), it is given the
  // task with them compiled away (pddl::compile_negative_conditions).
  bool negative_conditions = true;
};

// The conventions of well-known planners, by name: "popf", "optic",
// "lpg-td", "tfd", with the separation each keeps. Empty when the name is
// unknown.
std::optional<ExternalPlannerConfig> external_preset(std::string_view name);
std::string external_preset_names();  // "popf, optic, lpg-td, tfd"
std::vector<std::string> external_preset_list();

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
