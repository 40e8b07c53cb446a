#include "net/remote_planner.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <thread>
#include <utility>

#include "net/dds_error.hpp"
#include "net/topics.hpp"
#include "pddl/ground_task.hpp"
#include "pddl/syntax_error.hpp"
#include "pddl/validator.hpp"
#include "pddl/writer.hpp"

namespace mba::net {
namespace {

using Clock = std::chrono::steady_clock;

// How often a waiting call looks for planner processes that appeared, and
// how long the receiving thread sleeps between looks at its stop token.
constexpr auto kLook = std::chrono::milliseconds{50};
constexpr auto kReceiveSlice = std::chrono::milliseconds{100};
// Other callers' results share the topic: room for them besides ours.
constexpr int kResultDepth = 100;

// Unique among the callers that may share a domain: two decision layers on
// one host, or one started again with the same pid, still differ.
std::string make_client_id() {
  std::array<char, 256> host{};
  if (gethostname(host.data(), host.size() - 1) != 0 || host[0] == '\0') host = {'h', 'o', 's', 't'};
  std::random_device random;
  return fmt::format("{}-{}-{:08x}", host.data(), getpid(), random());
}

std::string seconds_text(std::chrono::milliseconds d) {
  return fmt::format("{:g} s", static_cast<double>(d.count()) / 1000.0);
}

planner::PlanResult ended(planner::PlanStatus status, std::string message) {
  planner::PlanResult r;
  r.status = status;
  r.message = std::move(message);
  return r;
}

// The answer as a planner's result. A plan counts only once it has been
// read and validated against the caller's own problem: the process at the
// other end is as much a black box as any external planner.
planner::PlanResult result_of(const PlanningAnswer& a, const planner::PlanRequest& request) {
  using planner::PlanStatus;
  if (a.status == planning_status::plan) {
    planner::PlanResult r;
    pddl::Plan plan;
    try {
      plan = pddl::parse_plan(a.plan, "the planner process's plan");
    } catch (const pddl::SyntaxError& e) {
      return ended(PlanStatus::Failed, fmt::format("the planner process sent a plan that does not read: {}", e.what()));
    }
    // As tight as the planner that made it keeps (OPTIC's 0.001 s), never
    // tighter: a plan must not pass for valid by claiming a tiny tolerance.
    const double separation = std::isfinite(a.separation) ? std::clamp(a.separation, 0.001, 0.01) : 0.01;
    try {
      const pddl::ValidationResult check =
          pddl::validate(pddl::ground(*request.domain, *request.problem), plan, {.tolerance = separation});
      if (!check.valid)
        return ended(PlanStatus::Failed, fmt::format("the planner process sent an invalid plan: {}", check.describe()));
      r.makespan = check.makespan;
      r.metric = check.metric;
    } catch (const std::exception& e) {
      return ended(PlanStatus::Failed, fmt::format("the planner process's plan cannot be checked: {}", e.what()));
    }
    r.status =
        a.message == planner::to_string(PlanStatus::SolvedOptimal) ? PlanStatus::SolvedOptimal : PlanStatus::Solved;
    r.plan = std::move(plan);
    r.separation = separation;
    r.statistics.plans_found = 1;
    return r;
  }
  const auto said = [&](std::string_view otherwise) { return a.message.empty() ? std::string{otherwise} : a.message; };
  if (a.status == planning_status::unsolvable)
    return ended(PlanStatus::Unsolvable, said("the planner process proved the problem unsolvable"));
  if (a.status == planning_status::timeout)
    return ended(PlanStatus::NoPlanInTime, said("the planner process found no plan in time"));
  if (a.status == planning_status::error)
    return ended(PlanStatus::Failed, fmt::format("the planner process failed: {}", said("no reason given")));
  return ended(PlanStatus::Failed, fmt::format("the planner process answered with an unknown status '{}'", a.status));
}

}  // namespace

RemotePlanner::RemotePlanner(const Participant& participant, const TopicNames& names, RemotePlannerOptions options)
    : options_(options),
      domain_(participant.domain()),
      client_(make_client_id()),
      requests_(participant, names, topics::planning_request),
      results_(participant, names, topics::planning_result, with_depth(topics::planning_result.qos, kResultDepth)),
      receiver_([this](const std::stop_token& stop) { receive(stop); }) {}

RemotePlanner::~RemotePlanner() = default;

// By looking, not by the writer's wait for readers: a call waiting at the
// same time reads the writer's matches too, which resets what that waits on.
bool RemotePlanner::wait_for_planners(std::size_t count, std::chrono::nanoseconds timeout) const {
  const auto deadline = Clock::now() + timeout;
  while (planners() < count) {
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(kLook / 5);
  }
  return true;
}

planner::PlanResult RemotePlanner::plan(const planner::PlanRequest& request, std::stop_token stop) {
  using planner::PlanStatus;
  const auto began = Clock::now();
  const auto finish = [&](planner::PlanResult r) {
    r.statistics.total_seconds = std::chrono::duration<double>(Clock::now() - began).count();
    return r;
  };
  if (request.domain == nullptr || request.problem == nullptr)
    return finish(ended(PlanStatus::Failed, "no domain or problem to plan for"));
  PlanningCall call;
  call.domain = pddl::write_domain(*request.domain);
  call.problem = pddl::write_problem(*request.problem);
  call.time_limit = std::chrono::duration<double>(request.time_limit).count();
  call.anytime = request.anytime;
  call.max_expansions = request.max_expansions;
  std::uint64_t mine = 0;
  {
    const std::lock_guard lock(mutex_);
    mine = ++calls_;
    call.call_id = format_call_id({client_, mine});
    awaited_ = call.call_id;
    answer_.reset();
  }
  changed_.notify_all();  // a call still waiting gives way to this one
  const Sample<msgs::PlanningRequest> message = to_message(call);
  const auto deadline = began + request.time_limit + options_.transport_allowance;
  std::size_t seen = 0;      // planner processes at the last look
  bool any_planner = false;  // whether one was there at all
  auto next_send = began;

  std::unique_lock lock(mutex_);
  const auto give_up = [&](PlanStatus status, std::string why) {
    awaited_.clear();
    return finish(ended(status, std::move(why)));
  };
  for (;;) {
    if (calls_ != mine) return finish(ended(PlanStatus::Cancelled, "a newer call took its place"));
    if (answer_) {
      const PlanningAnswer answer = std::move(*answer_);
      answer_.reset();
      awaited_.clear();
      lock.unlock();
      return finish(result_of(answer, request));
    }
    if (!broken_.empty()) return give_up(PlanStatus::Failed, broken_);
    if (stop.stop_requested()) return give_up(PlanStatus::Cancelled, "cancelled by the caller");
    const auto now = Clock::now();
    if (now >= deadline)
      return give_up(PlanStatus::Failed,
                     fmt::format("no planner answered within {}{}", seconds_text(request.time_limit),
                                 any_planner ? "" : fmt::format(" (no planner process on DDS domain {})", domain_)));
    lock.unlock();
    // Sent when a planner process appears and again now and then, so that
    // one that joined late or missed it still gets the call.
    const std::size_t planners = requests_.matched_readers();
    any_planner = any_planner || planners > 0;
    if (planners > 0 && (planners > seen || now >= next_send)) {
      bool sent = false;
      try {
        sent = requests_.write(message);
      } catch (const DdsError& e) {
        lock.lock();
        if (calls_ != mine) return finish(ended(PlanStatus::Cancelled, "a newer call took its place"));
        return give_up(PlanStatus::Failed, fmt::format("the call could not be sent: {}", e.what()));
      }
      next_send = sent ? now + options_.resend_every : now;  // not taken up: try again at the next look
    }
    seen = planners;
    lock.lock();
    changed_.wait_until(lock, stop, std::min(deadline, now + kLook),
                        [&] { return answer_.has_value() || calls_ != mine || !broken_.empty(); });
  }
}

void RemotePlanner::receive(const std::stop_token& stop) {
  try {
    while (!stop.stop_requested()) {
      if (!results_.wait(kReceiveSlice)) continue;
      for (const auto& sample : results_.take()) {
        PlanningAnswer answer = from_message(*sample);
        const std::lock_guard lock(mutex_);
        if (awaited_.empty() || answer.call_id != awaited_ || answer_) continue;  // another call's, or a repeat
        answer_ = std::move(answer);
        changed_.notify_all();
      }
    }
  } catch (const std::exception& e) {
    const std::lock_guard lock(mutex_);
    broken_ = fmt::format("the planner's results can no longer be read: {}", e.what());
    changed_.notify_all();
  }
}

}  // namespace mba::net
