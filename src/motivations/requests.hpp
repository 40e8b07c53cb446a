#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "geometry/mission_time.hpp"

namespace mba {

struct GuardRequest {
  std::string area;
  TimePoint start;
  Duration duration{};
  std::optional<double> priority;  // for the planner; its default by type when absent
};

struct DeliverRequest {
  std::string from;
  std::string to;
  std::optional<double> priority;
};

struct CancelRequest {
  std::string id;  // the request to cancel
};

// What a user asks of the robot, and when; Obey turns them into tasks.
struct UserRequest {
  TimePoint at;
  std::string id;
  std::variant<GuardRequest, DeliverRequest, CancelRequest> what;
};

}  // namespace mba
