#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>

#include "pddl/model.hpp"
#include "pddl/plan.hpp"

namespace mba::planner {

// One planning call: a domain and a problem, a time limit, and whether to
// keep improving a first plan until the limit (anytime) or stop at it.
struct PlanRequest {
  const pddl::Domain* domain = nullptr;
  const pddl::Problem* problem = nullptr;
  std::chrono::milliseconds time_limit{10'000};
  bool anytime = true;
  // A budget of expanded states instead of time, for the built-in planner:
  // the same request then gives the same plan on any machine, which keeps
  // simulated runs deterministic. 0: no budget. External planners ignore it.
  std::size_t max_expansions = 0;
};

enum class PlanStatus {
  Solved,         // a plan; better ones may exist
  SolvedOptimal,  // a plan, and the search space is exhausted: none is better
  Unsolvable,     // proven: no plan exists
  NoPlanInTime,   // the time limit came first
  Cancelled,      // the caller's stop token came first
  Failed,         // the planner could not run or gave nothing usable
};

const char* to_string(PlanStatus status);

struct SearchStatistics {
  std::size_t expanded = 0;
  std::size_t generated = 0;
  std::size_t plans_found = 0;
  std::optional<double> first_plan_seconds;
  std::optional<double> best_plan_seconds;
  double total_seconds = 0.0;
};

struct PlanResult {
  PlanStatus status = PlanStatus::Failed;
  std::optional<pddl::Plan> plan;  // the best plan, validated
  double makespan = 0.0;
  std::optional<double> metric;  // the problem's metric on the best plan
  std::string message;           // why, when there is no plan
  // The gap the plan keeps between happenings that interfere, which it is
  // validated with (VAL's -t): 0.01 s, VAL's default, or the planner's own
  // (OPTIC and POPF keep 0.001 s). Whoever checks the plan again uses it.
  double separation = 0.01;
  SearchStatistics statistics;

  [[nodiscard]] bool has_plan() const { return plan.has_value(); }
};

// A PDDL 2.2 planner used as a black box: the built-in one, or an external
// program. Implementations must return (never throw) on bad problems,
// timeouts and cancellation, and must only return plans that validate.
class Planner {
 public:
  virtual ~Planner() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  virtual PlanResult plan(const PlanRequest& request, std::stop_token stop) = 0;
};

}  // namespace mba::planner
