#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <stop_token>
#include <string>

#include "net/mba_messages.hpp"
#include "net/participant.hpp"
#include "net/planning_wire.hpp"
#include "net/reader.hpp"
#include "net/topic_names.hpp"
#include "net/writer.hpp"
#include "planner/planner.hpp"

namespace mba::net {

// What the server did with one call, for its log.
struct ServedCall {
  std::string call_id;
  std::string status;    // as answered (plan, unsolvable, timeout, error), or superseded: not answered
  double seconds = 0.0;  // from the call's reception to its answer
  std::string summary;   // "7 steps, makespan 63.2 s (solved)", or why there is no plan
};

// A planner behind mba/planning_request and mba/planning_result: what runs
// in `mba planner serve`. It parses each call's PDDL, runs its engine with
// the call's time limit (less a little for the answer to travel) and a stop
// token, and answers with the call's id.
//
// Calls are served one at a time, in the order they come. A newer call from
// the client whose call is running stops that one, which goes unanswered:
// a client (RemotePlanner) makes one call at a time, so it has given up on
// the older. Its older calls still queued are dropped too. A call heard
// again (clients repeat a call until it is answered) is served once, and a
// repeat of one already answered gets the same answer again.
class PlannerServer {
 public:
  // `engine` must outlive the server. The participant may be shared.
  PlannerServer(const Participant& participant, planner::Planner& engine, const TopicNames& names = {});
  ~PlannerServer();
  PlannerServer(const PlannerServer&) = delete;
  PlannerServer& operator=(const PlannerServer&) = delete;

  // Serves until `stop` is requested; a call running then is stopped and
  // answered with an error. `served` hears of each call answered, from the
  // thread that planned it, one call at a time.
  void serve(std::stop_token stop, const std::function<void(const ServedCall&)>& served = {});

 private:
  struct Queued {
    PlanningCall call;
    CallId id;
    std::chrono::steady_clock::time_point received;
  };
  struct Job;

  // A call heard: queued, or dropped as a repeat or a stale one.
  void admit(PlanningCall call);
  void start_next(const std::function<void(const ServedCall&)>& served);
  // Once the job has finished: its answer kept for repeats, the job gone.
  void collect();
  // Plans for one call (on the job's thread).
  [[nodiscard]] PlanningAnswer answer(const Queued& q, std::stop_token stop);
  void send(const PlanningAnswer& answer);

  planner::Planner& engine_;
  Reader<msgs::PlanningRequest> requests_;
  Writer<msgs::PlanningResult> results_;
  std::mutex send_mutex_;  // the job's thread and the serving one both answer
  std::deque<Queued> queue_;
  std::map<std::string, std::uint64_t> newest_;  // by client, the newest call number heard
  std::deque<PlanningAnswer> answered_;          // the latest answers, for repeats
  std::unique_ptr<Job> job_;                     // the call being served
};

}  // namespace mba::net
