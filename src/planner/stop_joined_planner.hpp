#pragma once

#include <memory>
#include <stop_token>
#include <string>

#include "planner/planner.hpp"

namespace mba::planner {

// A planner whose every call also ends when a second stop is requested:
// the run's (a signal), besides the caller's own (a newer event). A call
// made without a stop of its own (a simulated run's) can thus still be
// stopped, and an external planner's process and folder go with it.
class StopJoinedPlanner final : public Planner {
 public:
  StopJoinedPlanner(std::unique_ptr<Planner> inner, std::stop_token also);
  [[nodiscard]] std::string name() const override { return inner_->name(); }
  PlanResult plan(const PlanRequest& request, std::stop_token stop) override;

 private:
  std::unique_ptr<Planner> inner_;
  std::stop_token also_;
};

}  // namespace mba::planner
