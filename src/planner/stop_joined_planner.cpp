#include "planner/stop_joined_planner.hpp"

namespace mba::planner {

StopJoinedPlanner::StopJoinedPlanner(std::unique_ptr<Planner> inner, std::stop_token also)
    : inner_(std::move(inner)), also_(std::move(also)) {}

PlanResult StopJoinedPlanner::plan(const PlanRequest& request, std::stop_token stop) {
  std::stop_source joined;
  const auto stop_joined = [&joined] { joined.request_stop(); };
  // Each callback runs at once if its stop was already requested.
  const std::stop_callback on_caller(stop, stop_joined);
  const std::stop_callback on_also(also_, stop_joined);
  return inner_->plan(request, joined.get_token());
}

}  // namespace mba::planner
