#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/task.hpp"
#include "motivations/requests.hpp"

namespace mba {

// Switches the Plan motivation on or off. Scripted switches are the
// scenario's (ScenarioSpec::planner_switches); this one comes while it runs.
struct PlannerRequest {
  bool on = false;
};

// A request that arrives while the robot runs (from the network): a task
// of any type the application declares (its parameters as text, which
// Obey reads by their kinds), a cancellation, or a planner switch. It has
// no time of its own: it is made when Obey takes it.
struct IncomingRequest {
  std::string id;  // empty: Obey names it (net-1, net-2 ...)
  std::variant<NamedTaskRequest, CancelRequest, PlannerRequest> what;
};

// What became of one request: accepted, with the task it made (none for a
// cancellation or a planner switch), or refused with the reason.
struct RequestAnswer {
  std::string request_id;
  bool accepted = false;
  TaskId task;
  std::string reason;  // empty when accepted
};

// The mailbox between whoever receives requests (the network bridge, on its
// thread) and Obey (on its own): requests in, answers out, and the planner
// switches Obey accepted, for the composition root to apply (Obey knows
// nothing of the Plan motivation). Both queues are bounded so that a burst
// costs memory and time in proportion to the bounds, never to the burst:
// what does not fit is dropped and counted.
class RequestInbox {
 public:
  explicit RequestInbox(std::size_t capacity = 64, std::size_t answer_capacity = 256);
  RequestInbox(const RequestInbox&) = delete;
  RequestInbox& operator=(const RequestInbox&) = delete;

  // False when `capacity` requests are already waiting: the request is
  // dropped, and counted.
  bool push(IncomingRequest request);
  // Up to `max` waiting requests, oldest first.
  [[nodiscard]] std::vector<IncomingRequest> take(std::size_t max);

  // False when `answer_capacity` answers are already waiting (dropped, counted).
  bool answer(RequestAnswer answer);
  [[nodiscard]] std::vector<RequestAnswer> take_answers(std::size_t max);

  // Records an accepted planner switch; a later one replaces it, since only
  // the last one counts once they are applied.
  void switch_planner(bool on);
  // The switch to apply, once.
  [[nodiscard]] std::optional<bool> take_planner_switch();

  [[nodiscard]] std::size_t size() const;
  [[nodiscard]] std::size_t capacity() const { return capacity_; }
  [[nodiscard]] std::uint64_t dropped() const;
  [[nodiscard]] std::uint64_t answers_dropped() const;

 private:
  const std::size_t capacity_;
  const std::size_t answer_capacity_;
  mutable std::mutex mutex_;
  std::deque<IncomingRequest> requests_;
  std::deque<RequestAnswer> answers_;
  std::optional<bool> planner_switch_;
  std::uint64_t dropped_ = 0;
  std::uint64_t answers_dropped_ = 0;
};

}  // namespace mba
