#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/parameters.hpp"
#include "geometry/mission_time.hpp"

namespace mba {

// A task of any type the application declares, with its parameters as
// the declaration says (a Guard: area, start, duration).
struct TaskRequest {
  std::string type;
  Parameters params;
  std::optional<double> priority;  // for the planner; its default by type when absent
};

// A task as a user over the network types it: each parameter as text, to
// be read by the kind its type declares (Obey does, and refuses what does
// not read). The one kind of task request the network and the request
// inbox carry: the shorthands are made into it where they are typed.
struct NamedTaskRequest {
  std::string type;
  std::vector<std::pair<std::string, std::string>> params;
  std::optional<double> priority;
};

// A typed request as text that reads back the same (exact_text).
[[nodiscard]] NamedTaskRequest as_text(const TaskRequest& request);

// The paper's shorthand requests (`guard:` and `deliver:` in a scenario,
// the kinds guard and deliver on the wire) as the tasks they ask for: the
// application's Guard and Deliver-Message, like any other type.
[[nodiscard]] TaskRequest guard_request(std::string area, TimePoint start, Duration duration,
                                        std::optional<double> priority = std::nullopt);
[[nodiscard]] TaskRequest delivery_request(std::string from, std::string to,
                                           std::optional<double> priority = std::nullopt);

struct CancelRequest {
  std::string id;  // the request to cancel
};

// What a user asks of the robot, and when; Obey turns them into tasks.
struct UserRequest {
  TimePoint at;
  std::string id;
  std::variant<TaskRequest, CancelRequest> what;
};

}  // namespace mba
