#include "motivations/requests.hpp"

#include "application/paper_application.hpp"

namespace mba {

NamedTaskRequest as_text(const TaskRequest& request) {
  NamedTaskRequest out{request.type, {}, request.priority};
  for (const auto& [name, value] : request.params) out.params.emplace_back(name, exact_text(value));
  return out;
}

TaskRequest guard_request(std::string area, TimePoint start, Duration duration, std::optional<double> priority) {
  return {std::string{app::kGuardType},
          {{"area", WaypointRef{std::move(area)}}, {"start", start}, {"duration", duration}},
          priority};
}

TaskRequest delivery_request(std::string from, std::string to, std::optional<double> priority) {
  return {std::string{app::kDeliveryType},
          {{"from", WaypointRef{std::move(from)}}, {"to", WaypointRef{std::move(to)}}},
          priority};
}

}  // namespace mba
