#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>
#include <string_view>
#include <thread>

#include "net/mba_messages.hpp"
#include "net/participant.hpp"
#include "net/planning_wire.hpp"
#include "net/reader.hpp"
#include "net/topic_names.hpp"
#include "net/writer.hpp"
#include "planner/planner.hpp"

namespace mba::net {

// The engine's name in a scenario's `planner: {engine: remote}`.
inline constexpr std::string_view kRemoteEngine = "remote";

struct RemotePlannerOptions {
  // The planner process answers within the call's time limit; the caller
  // waits this much longer for the answer to travel before giving up.
  std::chrono::milliseconds transport_allowance{250};
  // Until an answer comes the call goes out again this often, and at once
  // when another planner process appears: one started after the call, or
  // one that had not yet heard of this caller, still gets it. A planner
  // process serves a call once, however often it hears it.
  std::chrono::milliseconds resend_every{1000};
};

// A planner in another process (`mba planner serve`), reached over DDS.
// Each call sends the domain and problem as PDDL text, with a call id and
// its time limit, on mba/planning_request, and waits for the result with
// that id on mba/planning_result (results for other ids are ignored) until
// the time limit passes or the stop token fires. No answer in time, from a
// planner process too slow, dead or never started, is a failure like any
// other planner's ("no planner answered within 5 s"); the plan that comes
// back is parsed and validated before it is returned. Planner processes
// come and go through DDS discovery alone: the next call reaches whichever
// is there.
//
// Calls are one at a time: a call started while another waits makes that
// one return Cancelled (the reactive engine cancels a call before it starts
// the next anyway), and the planner process drops the superseded call.
//
// It takes the process's participant, which it must not outlive: Cyclone
// allows one configured participant per domain and process, so the decision
// layer's modules share one.
class RemotePlanner final : public planner::Planner {
 public:
  explicit RemotePlanner(const Participant& participant, const TopicNames& names = {},
                         RemotePlannerOptions options = {});
  ~RemotePlanner() override;
  RemotePlanner(const RemotePlanner&) = delete;
  RemotePlanner& operator=(const RemotePlanner&) = delete;

  [[nodiscard]] std::string name() const override { return "remote"; }
  planner::PlanResult plan(const planner::PlanRequest& request, std::stop_token stop) override;

  // The planner processes this caller has discovered (readers of its calls;
  // one killed stays counted until its DDS lease runs out, 10 s by default).
  [[nodiscard]] std::size_t planners() const { return requests_.matched_readers(); }
  // Waits until `count` planner processes are discovered, or the timeout passes.
  [[nodiscard]] bool wait_for_planners(std::size_t count, std::chrono::nanoseconds timeout) const;

 private:
  // The receiving thread: hands the awaited call its answer.
  void receive(const std::stop_token& stop);

  RemotePlannerOptions options_;
  std::uint32_t domain_;
  std::string client_;  // this caller's part of the call ids
  Writer<msgs::PlanningRequest> requests_;
  Reader<msgs::PlanningResult> results_;
  std::mutex mutex_;  // guards what follows, up to the thread
  std::condition_variable_any changed_;
  std::uint64_t calls_ = 0;  // the number of the newest call
  std::string awaited_;      // its id while it waits; empty otherwise
  std::optional<PlanningAnswer> answer_;
  std::string broken_;     // why receiving stopped, if it did
  std::jthread receiver_;  // last: it stops before what it uses goes
};

}  // namespace mba::net
