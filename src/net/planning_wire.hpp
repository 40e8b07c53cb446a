#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "net/mba_messages.hpp"
#include "net/sample.hpp"

// What a planning call and its answer look like on mba/planning_request and
// mba/planning_result, shared by the caller (RemotePlanner) and the planner
// process (PlannerServer) so that the two cannot disagree.
namespace mba::net {

// A call's id: "<client>:<number>". The client names one caller uniquely
// (its host, process and a random part); the number grows with each of its
// calls, so that a planner process tells a client's newer call from a
// repeat or a stale one. Ids of any other shape (a user's "call-1") are a
// client of their own with number 0: served, never compared.
struct CallId {
  std::string client;
  std::uint64_t number = 0;
};

[[nodiscard]] std::string format_call_id(const CallId& id);
[[nodiscard]] CallId parse_call_id(std::string_view text);

// PlanningResult's statuses.
namespace planning_status {
inline constexpr std::string_view plan = "plan";
inline constexpr std::string_view unsolvable = "unsolvable";
inline constexpr std::string_view timeout = "timeout";
inline constexpr std::string_view error = "error";
}  // namespace planning_status

// A PlanningRequest's fields as C++ values.
struct PlanningCall {
  std::string call_id;
  std::string domain;       // PDDL text
  std::string problem;      // PDDL text
  double time_limit = 0.0;  // seconds from the call's reception
  bool anytime = false;     // improve the first plan until the time limit
  // The built-in planner's budget of expanded states (0: none): the same
  // call then gives the same plan on any machine.
  std::uint64_t max_expansions = 0;
};

// A PlanningResult's fields as C++ values. With a plan, `message` is the
// planner's own word for it ("solved", "solved optimally"); without, why.
struct PlanningAnswer {
  std::string call_id;
  std::string status;
  std::string plan;  // IPC format
  double makespan = std::numeric_limits<double>::quiet_NaN();
  double cpu_seconds = 0.0;
  std::string message;
  double separation = std::numeric_limits<double>::quiet_NaN();  // what the plan is validated with
};

[[nodiscard]] Sample<msgs::PlanningRequest> to_message(const PlanningCall& call);
[[nodiscard]] PlanningCall from_message(const msgs::PlanningRequest& message);
[[nodiscard]] Sample<msgs::PlanningResult> to_message(const PlanningAnswer& answer);
[[nodiscard]] PlanningAnswer from_message(const msgs::PlanningResult& message);

}  // namespace mba::net
