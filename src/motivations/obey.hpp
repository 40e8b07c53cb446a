#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "core/motivation.hpp"
#include "motivations/request_inbox.hpp"
#include "motivations/requests.hpp"
#include "motivations/world_model.hpp"

namespace mba {

// Obey (instinctual): takes the user's requests at their times — a task of
// any type the application declares (the paper's Guard and Deliver-Message
// by their shorthand too) becomes a high-level task it recommends; a
// cancellation cancels the task of an earlier request.
//
// With an inbox it also takes the requests that arrive while it runs, a few
// each tick, and answers each one. Scripted requests were checked when their
// file was read; these are checked here, against the world as it is now:
// a type the application declares with its parameters, known waypoints,
// a period (a Guard's) that starts no earlier than now, durations that last, a
// cancellation of a request it knows and that is still open, an id not used
// before (an empty one is made: net-1, net-2 ...). A refused request changes
// nothing. A planner switch is accepted and left in the inbox for the
// composition root to apply, as it applies the scripted ones.
class Obey final : public Motivation {
 public:
  // At most this many incoming requests are taken per tick, so that a burst
  // spreads over ticks instead of making one of them long.
  static constexpr std::size_t kTakenPerTick = 16;

  // `world` and `inbox` must outlive it; without an inbox it takes the
  // scripted requests only.
  Obey(std::vector<UserRequest> requests, const WorldModel& world, RequestInbox* inbox = nullptr,
       Duration period = std::chrono::milliseconds(100));
  SourceKind kind() const override { return SourceKind::Instinctual; }
  Duration period() const override { return period_; }
  void tick(MotivationContext& context) override;

  // The task made for each request id so far.
  [[nodiscard]] const std::map<std::string, TaskId>& tasks_by_request() const { return tasks_; }

 private:
  // The task a request asks for, recommended.
  TaskId task(MotivationContext& c, const std::string& id, const TaskRequest& request);
  void cancel(MotivationContext& c, const CancelRequest& cancel);

  RequestAnswer answer(MotivationContext& c, IncomingRequest request);
  // Why the request cannot be done, or nothing when it can.
  [[nodiscard]] std::optional<std::string> refusal(const MotivationContext& c, const IncomingRequest& request) const;
  [[nodiscard]] std::optional<std::string> refusal(const MotivationContext& c, const TaskRequest& request) const;
  // The task with its parameters read by the kinds its type declares, or why not.
  [[nodiscard]] std::variant<TaskRequest, std::string> typed(const NamedTaskRequest& request) const;
  [[nodiscard]] std::optional<std::string> unknown_place(const std::string& name) const;
  [[nodiscard]] std::string fresh_id();

  std::vector<UserRequest> requests_;  // in time order
  Duration period_;
  const WorldModel* world_;
  RequestInbox* inbox_ = nullptr;
  std::size_t next_ = 0;
  std::map<std::string, TaskId> tasks_;
  // Every id a request has or will have: the scripted ones from the start,
  // so that an incoming request cannot take the id of one still to come.
  std::set<std::string> used_ids_;
  std::size_t made_ids_ = 0;
};

}  // namespace mba
