#include "net/planner_server.hpp"

#include <fmt/format.h>
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <ctime>
#include <optional>
#include <thread>
#include <utility>

#include "net/dds_error.hpp"
#include "net/topics.hpp"
#include "pddl/parser.hpp"
#include "pddl/plan.hpp"

namespace mba::net {
namespace {

using Clock = std::chrono::steady_clock;

// How long the serving loop sleeps between looks at its stop token and at
// a job that may have finished: the delay before a queued call starts.
constexpr auto kSlice = std::chrono::milliseconds{20};
// Clients repeat their calls until answered, and several may share the
// topic: room for that in the reader, and bounds on what is kept.
constexpr int kRequestDepth = 100;
constexpr std::size_t kMaxQueued = 100;
constexpr std::size_t kAnswersKept = 16;
// A caller that has just started may not yet be known to the writer.
constexpr auto kReaderWait = std::chrono::milliseconds{200};

// The share of a call's time limit kept for its answer to travel back: the
// caller gives up soon after the limit.
double reserve_for(double time_limit) { return std::clamp(0.1 * time_limit, 0.02, 0.5); }

// This process's CPU time and its finished children's (external planners).
double cpu_seconds() {
  timespec own{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &own);
  rusage children{};
  getrusage(RUSAGE_CHILDREN, &children);
  const auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  return static_cast<double>(own.tv_sec) + 1e-9 * static_cast<double>(own.tv_nsec) + seconds(children.ru_utime) +
         seconds(children.ru_stime);
}

std::string summary_of(const PlanningAnswer& a) {
  if (a.status != planning_status::plan) return a.message;
  std::size_t steps = 0;
  std::size_t begin = 0;
  while (begin < a.plan.size()) {
    std::size_t end = a.plan.find('\n', begin);
    if (end == std::string::npos) end = a.plan.size();
    if (a.plan.find_first_not_of(" \t\r", begin) < end) ++steps;
    begin = end + 1;
  }
  return fmt::format("{} steps, makespan {:.1f} s ({})", steps, a.makespan, a.message);
}

}  // namespace

// The call being served, on a thread of its own so that the serving loop
// keeps hearing calls (and can stop this one) meanwhile.
struct PlannerServer::Job {
  Queued queued;
  std::function<void(const ServedCall&)> served;
  std::atomic<bool> superseded{false};
  std::atomic<bool> done{false};
  std::optional<PlanningAnswer> answer;  // written before `done`, read after
  std::jthread worker;                   // last: joined before the rest goes
};

PlannerServer::PlannerServer(const Participant& participant, planner::Planner& engine, const TopicNames& names)
    : engine_(engine),
      requests_(participant, names, topics::planning_request, with_depth(topics::planning_request.qos, kRequestDepth)),
      results_(participant, names, topics::planning_result) {}

PlannerServer::~PlannerServer() = default;

void PlannerServer::serve(std::stop_token stop, const std::function<void(const ServedCall&)>& served) {
  while (!stop.stop_requested()) {
    if (requests_.wait(kSlice))
      for (const auto& sample : requests_.take()) admit(from_message(*sample));
    collect();
    if (!job_) start_next(served);
  }
  job_.reset();  // stops the call running: it is answered that the planner stops
}

void PlannerServer::admit(PlanningCall call) {
  for (const PlanningAnswer& a : answered_) {
    if (a.call_id != call.call_id) continue;
    send(a);  // a repeat: the caller has not had the answer
    return;
  }
  if (job_ && job_->queued.call.call_id == call.call_id) return;
  if (std::ranges::any_of(queue_, [&](const Queued& q) { return q.call.call_id == call.call_id; })) return;
  const CallId id = parse_call_id(call.call_id);
  if (id.number > 0) {
    std::uint64_t& newest = newest_[id.client];
    if (id.number <= newest) return;  // older than one heard: its client has moved on
    newest = id.number;
    // The client has given up on its older calls.
    if (job_ && job_->queued.id.client == id.client && job_->queued.id.number > 0) {
      job_->superseded = true;
      job_->worker.request_stop();
    }
    std::erase_if(queue_, [&](const Queued& q) { return q.id.client == id.client && q.id.number > 0; });
  }
  queue_.push_back({std::move(call), id, Clock::now()});
  if (queue_.size() > kMaxQueued) queue_.pop_front();
}

void PlannerServer::collect() {
  if (!job_ || !job_->done) return;
  job_->worker.join();
  if (job_->answer) {
    answered_.push_back(std::move(*job_->answer));
    if (answered_.size() > kAnswersKept) answered_.pop_front();
  }
  job_.reset();
}

void PlannerServer::start_next(const std::function<void(const ServedCall&)>& served) {
  if (queue_.empty()) return;
  job_ = std::make_unique<Job>();
  job_->queued = std::move(queue_.front());
  job_->served = served;
  queue_.pop_front();
  Job* job = job_.get();
  job->worker = std::jthread([this, job](const std::stop_token& stop) {
    const Queued& q = job->queued;
    PlanningAnswer a = answer(q, stop);
    ServedCall log{q.call.call_id, a.status, 0.0, summary_of(a)};
    try {
      if (job->superseded) {
        log.status = "superseded";
        log.summary = "a newer call from its client took its place: not answered";
      } else {
        send(a);
        job->answer = std::move(a);
      }
    } catch (const DdsError& e) {
      log.summary = fmt::format("the answer could not be sent: {}", e.what());
    }
    log.seconds = std::chrono::duration<double>(Clock::now() - q.received).count();
    if (job->served) job->served(log);
    job->done = true;
  });
}

PlanningAnswer PlannerServer::answer(const Queued& q, std::stop_token stop) {
  PlanningAnswer a;
  a.call_id = q.call.call_id;
  const auto without_plan = [&](std::string_view status, std::string message) {
    a.status = status;
    a.message = std::move(message);
    return a;
  };
  const double limit = q.call.time_limit;
  if (!std::isfinite(limit) || limit <= 0.0)
    return without_plan(planning_status::error, "the time limit must be a positive number of seconds");
  const double waited = std::chrono::duration<double>(Clock::now() - q.received).count();
  const double budget = limit - waited - reserve_for(limit);
  if (budget <= 0.0)
    return without_plan(planning_status::timeout,
                        fmt::format("the call waited {:.1f} s behind others, its whole time limit", waited));
  pddl::Domain domain;
  pddl::Problem problem;
  try {
    domain = pddl::parse_domain(q.call.domain, "the call's domain");
    problem = pddl::parse_problem(q.call.problem, "the call's problem", domain);
  } catch (const std::exception& e) {
    return without_plan(planning_status::error, e.what());
  }
  const double cpu_before = cpu_seconds();
  planner::PlanResult r;
  try {
    const planner::PlanRequest request{&domain, &problem,
                                       std::chrono::milliseconds{static_cast<long>(std::floor(1000.0 * budget))},
                                       q.call.anytime, static_cast<std::size_t>(q.call.max_expansions)};
    r = engine_.plan(request, stop);
  } catch (const std::exception& e) {  // planners must not throw; one that does fails this call only
    r = {};
    r.message = fmt::format("{} threw: {}", engine_.name(), e.what());
  }
  a.cpu_seconds = cpu_seconds() - cpu_before;
  if (r.has_plan()) {
    a.status = planning_status::plan;
    a.plan = pddl::write_plan(*r.plan);
    a.makespan = r.makespan;
    a.separation = r.separation;
    a.message = planner::to_string(r.status);
    return a;
  }
  const auto said = [&](std::string otherwise) { return r.message.empty() ? otherwise : r.message; };
  switch (r.status) {
    case planner::PlanStatus::Unsolvable: return without_plan(planning_status::unsolvable, said("proven unsolvable"));
    case planner::PlanStatus::NoPlanInTime:
      return without_plan(planning_status::timeout, said(fmt::format("no plan within {:.2f} s", budget)));
    case planner::PlanStatus::Cancelled: return without_plan(planning_status::error, "the planner process is stopping");
    default: return without_plan(planning_status::error, said(fmt::format("{} gave no plan", engine_.name())));
  }
}

void PlannerServer::send(const PlanningAnswer& a) {
  const std::lock_guard lock(send_mutex_);
  if (results_.matched_readers() == 0) (void)results_.wait_for_readers(1, kReaderWait);
  (void)results_.write(to_message(a));  // not taken up: the caller asks again, and gets it then
}

}  // namespace mba::net
