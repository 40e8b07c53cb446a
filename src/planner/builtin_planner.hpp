#pragma once

#include <memory>

#include "planner/deferred_release.hpp"
#include "planner/planner.hpp"
#include "planner/temporal_search.hpp"

namespace mba::planner {

// The default planner: grounds the problem, runs the anytime temporal search
// and validates what it returns, so that a search bug shows as a failure
// rather than as a wrong plan given to the robot.
class BuiltinPlanner : public Planner {
 public:
  explicit BuiltinPlanner(SearchOptions options = {}) : options_(std::move(options)) {}
  [[nodiscard]] std::string name() const override { return "builtin"; }
  PlanResult plan(const PlanRequest& request, std::stop_token stop) override;

 private:
  SearchOptions options_;
  // The searches' states are freed here, after the plan is returned.
  std::unique_ptr<DeferredRelease> spent_states_ = std::make_unique<DeferredRelease>();
};

}  // namespace mba::planner
