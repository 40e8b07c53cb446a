#include "reactive/reactive_engine.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <utility>

#include "pddl/ground_task.hpp"
#include "pddl/validator.hpp"

namespace mba::reactive {
namespace {
constexpr double kNoPlan = 1e300;
}  // namespace

// One planner call in flight. Deferred (simulated time): computed at once,
// delivered at `ready_at`. Threaded: computed on `worker`, delivered when
// `done`; cancelling requests its stop.
// One planner call in flight: a first plan fast, then (anytime) a better
// one for the same goals. Deferred (simulated time): both computed at once,
// delivered after their latencies. Threaded: computed on `worker`, each
// delivered when ready; cancelling requests the worker's stop.
struct ReactiveEngine::Call {
  std::string reason;
  double requested_at = 0.0;  // the plans' time zero: the state they were made from
  double quick_ready_at = 0.0;
  double ready_at = 0.0;
  std::mutex mutex;  // guards the three below when threaded
  std::optional<GoalPlan> quick;
  std::optional<GoalPlan> improved;
  bool finished = false;
  bool quick_taken = false;
  std::jthread worker;
};

namespace {

// The anytime improvement of a first plan: the same goals, the best plan
// the budget allows.
// A limit no simulated call reaches (a day), where states bound the work.
constexpr std::chrono::milliseconds kNoClock{86'400'000};

GoalPlanningRequest improvement_of(GoalPlanningRequest job, const GoalPlan& quick) {
  job.goals = quick.kept;
  job.drop_first.reset();
  job.known_conflict = false;
  job.anytime = true;
  // A first plan that holds only at the top speed is improved at it.
  if (quick.at_top_speed) job.at_top_speed = true;
  return job;
}

}  // namespace

ReactiveEngine::ReactiveEngine(const pddl::Domain& domain, planner::Planner& planner, EngineOptions options)
    : domain_(domain), planner_(planner), options_(options) {}

ReactiveEngine::~ReactiveEngine() { cancel_call(); }

const PlannedAction* ReactiveEngine::current() const { return index_ < plan_.size() ? &plan_[index_] : nullptr; }

std::vector<EngineNotice> ReactiveEngine::take_notices() { return std::exchange(notices_, {}); }

void ReactiveEngine::cancel_call() {
  if (!call_) return;
  if (call_->worker.joinable()) {
    call_->worker.request_stop();
    call_->worker.join();
  }
  call_.reset();
}

void ReactiveEngine::clear() {
  cancel_call();
  goals_.clear();
  suspended_.clear();
  plan_.clear();
  index_ = 0;
  progress();
  stalled_ = false;
}

void ReactiveEngine::replan(const std::string& reason, const State& now) {
  progress();
  request(reason, now);
}

void ReactiveEngine::stall(const std::string& why, double now) {
  cancel_call();
  plan_.clear();
  index_ = 0;
  stalled_ = true;
  notices_.push_back({now, "plan_stalled", "", fmt::format("the plan makes no progress ({}): Plan stands back", why)});
}

bool ReactiveEngine::missed(const PlannedAction& a, double now, const std::string& how) {
  if (++misses_[a.describe()] < options_.misses_to_stall) return false;
  stall(fmt::format("{} {} {} times in a row", a.describe(), how, misses_[a.describe()]), now);
  return true;
}

void ReactiveEngine::request(const std::string& reason, const State& now, std::optional<std::string> drop_first,
                             std::string drop_reason) {
  cancel_call();  // a newer event: the call still running is superseded
  stalled_ = false;
  // With no goal, the robot's time is all spare: a plan for the spare-time
  // goals alone, if the state has any.
  if (goals_.empty() && now.spare_time.empty()) {
    plan_.clear();
    index_ = 0;
    return;
  }
  auto call = std::make_unique<Call>();
  call->reason = reason;
  call->requested_at = now.time;
  // Simulated (not threaded), the budgets of states alone bound the work,
  // so that a run gives the same answer on any machine: the clock's limits
  // are for real time.
  const bool by_the_clock = options_.threaded || options_.max_expansions == 0;
  GoalPlanningRequest job{.now = now,
                          .goals = goals_,
                          .drop_first = std::move(drop_first),
                          .drop_reason = std::move(drop_reason),
                          .time_limit = by_the_clock ? options_.time_limit : kNoClock,
                          .max_expansions = options_.max_expansions,
                          .anytime = false,
                          .choice_states = options_.choice_states,
                          .choice_time_limit = by_the_clock ? options_.choice_time_limit : kNoClock.zero(),
                          .known_conflict = !suspended_.empty()};
  const bool improve = options_.anytime;
  if (options_.threaded) {
    Call* target = call.get();
    call->worker = std::jthread([this, target, job = std::move(job), improve](std::stop_token stop) {
      GoalPlan quick = plan_for_goals(domain_, planner_, job, stop);
      const bool go_on = improve && quick.found && !quick.kept.empty() && !stop.stop_requested();
      const GoalPlanningRequest better = go_on ? improvement_of(job, quick) : job;
      {
        const std::lock_guard lock(target->mutex);
        target->quick = std::move(quick);
      }
      std::optional<GoalPlan> improved;
      if (go_on) improved = plan_for_goals(domain_, planner_, better, stop);
      const std::lock_guard lock(target->mutex);
      target->improved = std::move(improved);
      target->finished = true;
    });
  } else {
    call->quick = plan_for_goals(domain_, planner_, job, std::stop_token{});
    double cpu = call->quick->cpu_seconds;
    call->quick_ready_at = now.time + options_.latency.value_or(cpu);
    if (improve && call->quick->found && !call->quick->kept.empty()) {
      call->improved = plan_for_goals(domain_, planner_, improvement_of(job, *call->quick), std::stop_token{});
      cpu += call->improved->cpu_seconds;
    }
    call->ready_at = now.time + options_.latency.value_or(cpu);
    call->finished = true;
  }
  call_ = std::move(call);
}

const Goal* ReactiveEngine::find_goal(const std::string& id) const {
  for (const Goal& g : goals_) {
    if (g.id == id) return &g;
    for (const Goal& m : g.members)
      if (m.id == id) return &m;
  }
  return nullptr;
}

void ReactiveEngine::end_goal(const std::string& id, const std::string& why, double now) {
  std::erase_if(goals_, [&](const Goal& g) { return g.id == id; });
  suspended_.erase(id);
  notices_.push_back(
      {now, "goal_cancelled", id, fmt::format("goal {} cancelled: it can no longer be met: {}", id, why)});
}

void ReactiveEngine::take_choice(const GoalPlan& r, double now) {
  // What the call was asked may have ended meanwhile (its window closed).
  for (const auto& u : r.unreachable)
    if (find_goal(u.goal.id) != nullptr) end_goal(u.goal.id, u.reason, now);
  std::map<std::string, std::string> now_suspended;
  for (const auto& d : r.suspended) {
    if (find_goal(d.goal.id) == nullptr) continue;
    now_suspended[d.goal.id] = d.reason;
    if (!suspended_.contains(d.goal.id))
      notices_.push_back({now, "goal_suspended", d.goal.id, fmt::format("goal {} set aside: {}", d.goal.id, d.reason)});
  }
  for (const auto& [id, why] : suspended_) {
    if (now_suspended.contains(id) || find_goal(id) == nullptr) continue;
    notices_.push_back({now, "goal_resumed", id, fmt::format("goal {} taken up again: a plan meets it now", id)});
  }
  suspended_ = std::move(now_suspended);
}

void ReactiveEngine::end_closed(double now) {
  std::vector<std::string> closed;
  for (const auto& [id, why] : suspended_)
    if (const Goal* g = find_goal(id); g != nullptr && g->deadline && now > *g->deadline) closed.push_back(id);
  for (const std::string& id : closed) end_goal(id, "its window closed while it was set aside", now);
}

void ReactiveEngine::adopt(const GoalPlan& r, const std::string& reason, double origin, double now, bool improvement) {
  calls_ += r.calls;
  failures_ += r.failures;
  cpu_seconds_ += r.cpu_seconds;
  longest_call_ = std::max(longest_call_, r.cpu_seconds);
  notices_.push_back({now, "planner_call", "", fmt::format("{}: {}", reason, r.summary)});
  if (r.cancelled) return;
  if (r.planner_failed) {
    plan_.clear();  // the robot goes on with Select Task alone
    index_ = 0;
    return;
  }
  if (r.stuck) {
    // A bug to report, never a reason to cancel: the goals stay, Select
    // Task drives, and the next event plans again.
    notices_.push_back({now, "planner_stuck", "", r.summary});
    stall("no plan for goals that have no deadline", now);
    return;
  }
  // An improvement plans for the kept goals only: what is set aside stands.
  if (!improvement) take_choice(r, now);
  if (!r.found) {
    plan_.clear();
    index_ = 0;
    return;
  }
  // The plan's times are those of the state it was made from; the robot is
  // behind it by the latency, which the projection and timeouts allow for.
  plan_ = to_actions(r.plan, origin, r.kept);
  planned_for_.clear();
  for (const Goal& g : r.kept) planned_for_.push_back(g.id);
  plan_at_top_speed_ = r.at_top_speed;
  index_ = 0;
  current_since_ = now;
}

void ReactiveEngine::new_goal(Goal goal, const State& now) {
  const std::string id = goal.id;
  std::erase_if(goals_, [&](const Goal& g) { return g.id == id; });
  goals_.push_back(std::move(goal));
  progress();
  request(fmt::format("new goal {}", id), now);
}

void ReactiveEngine::update_goal(Goal goal) {
  const auto it = std::ranges::find(goals_, goal.id, &Goal::id);
  if (it != goals_.end()) *it = std::move(goal);
}

void ReactiveEngine::cancelled_goal(const std::string& id, const State& now, const std::string& why) {
  const auto it = std::ranges::find(goals_, id, &Goal::id);
  if (it == goals_.end()) return;
  suspended_.erase(id);
  for (const Goal& m : it->members) suspended_.erase(m.id);
  goals_.erase(it);
  progress();
  request(fmt::format("goal {} {}", id, why), now);
}

void ReactiveEngine::action_completed(const State& now) {
  if (index_ >= plan_.size()) return;
  ++index_;
  current_since_ = now.time;
  progress();
}

void ReactiveEngine::action_failed(const State& now) {
  const PlannedAction* a = current();
  if (a == nullptr || missed(*a, now.time, "failed")) return;
  request(fmt::format("action {} failed", a->describe()), now, a->goal);
}

void ReactiveEngine::sensed(const State& now, const State& projected) {
  // A plan that holds only at the top speed is tight by design: projecting
  // it at the average speed would call it late at every step. Its actions'
  // timeouts watch it instead.
  if (call_ || current() == nullptr || plan_at_top_speed_) return;
  if (projection_valid(projected)) return;
  notices_.push_back({now.time, "plan_invalid", "", "the rest of the plan, projected from the sensed state, fails"});
  request("sensed data", now);
}

void ReactiveEngine::tick(const State& now) {
  end_closed(now.time);
  if (call_) {
    std::optional<GoalPlan> quick;
    std::optional<GoalPlan> improved;
    bool finished = false;
    {
      std::unique_lock lock(call_->mutex, std::defer_lock);
      if (options_.threaded) lock.lock();
      const bool quick_due = options_.threaded || now.time >= call_->quick_ready_at;
      const bool all_due = call_->finished && (options_.threaded || now.time >= call_->ready_at);
      if (all_due) {
        finished = true;
        improved = std::move(call_->improved);
        if (!call_->quick_taken) quick = std::move(call_->quick);
      } else if (quick_due && call_->quick && !call_->quick_taken) {
        quick = std::move(call_->quick);
        call_->quick_taken = true;
      }
    }
    const std::string reason = call_->reason;
    const double origin = call_->requested_at;
    if (finished) cancel_call();
    double makespan = kNoPlan;
    bool quick_spares = false;
    if (quick) {
      makespan = quick->found ? quick->makespan : kNoPlan;
      quick_spares = !quick->spare_time.empty();
      adopt(*quick, reason, origin, now.time, false);
    }
    if (improved) {
      // Sooner, or as soon and using time the first plan would wait.
      const bool spares =
          !improved->spare_time.empty() && !quick_spares && improved->makespan <= makespan + kSpareTimeSlack;
      const bool better = improved->found && (improved->makespan < makespan - 1e-6 || spares) && !plan_.empty();
      calls_ += improved->calls;
      failures_ += improved->failures;
      if (better || !quick) {
        improved->calls = 0;
        improved->failures = 0;
        adopt(*improved, reason + " (improved)", origin, now.time, true);
      }
    }
    return;
  }
  const PlannedAction* a = current();
  if (a == nullptr) return;
  // An action the robot took up before its planned start (it was already
  // there) is timed from that start: the wait was planned, not slow.
  const double began = std::max(current_since_, a->start);
  const double allowed = a->duration * (1.0 + options_.timeout_margin) + options_.timeout_slack;
  const double deadline = std::max(began + allowed, a->end() + options_.timeout_slack);
  if (now.time > deadline && !missed(*a, now.time, "timed out"))
    request(
        fmt::format("action {} timed out ({:.0f} s, {:.0f} s planned)", a->describe(), now.time - began, a->duration),
        now, a->goal, "its action timed out and no plan meets it with the others now");
}

bool ReactiveEngine::projection_valid(const State& projected) const {
  if (current() == nullptr) return true;
  // The goals the plan is for, as they are now (a stage done moves them on).
  std::vector<Goal> planned;
  for (const std::string& id : planned_for_)
    if (const Goal* g = find_goal(id)) planned.push_back(*g);
  const pddl::Problem problem = make_problem(domain_, projected, planned);
  // The rest of the plan, each step no earlier than planned and after the
  // one before it, and as long as the domain makes it from there: a charge
  // from more battery than planned is shorter.
  std::vector<double> durations;
  for (std::size_t i = index_ + 1; i < plan_.size(); ++i) durations.push_back(plan_[i].duration);
  const auto retimed = [&] {
    pddl::Plan rest;
    double t = 0.0;
    constexpr double kSeparation = 0.02;
    for (std::size_t i = index_ + 1; i < plan_.size(); ++i) {
      const PlannedAction& s = plan_[i];
      pddl::PlanStep step = s.step;
      const double start = std::max(t + (i == index_ + 1 ? 0.0 : kSeparation), s.start - projected.time);
      step.time = std::max(0.0, start);
      step.duration = durations[i - index_ - 1];
      t = step.time + *step.duration;
      rest.steps.push_back(std::move(step));
    }
    return rest;
  };
  try {
    const pddl::GroundTask task = pddl::ground(domain_, problem);
    // Each mended duration is a step further on: at most one pass per step.
    for (std::size_t pass = 0; pass <= durations.size(); ++pass) {
      const pddl::ValidationResult r = pddl::validate(task, retimed());
      if (r.valid) return true;
      if (!r.violation || !r.violation->expected_duration || !r.violation->step) return false;
      const std::size_t at = *r.violation->step;
      if (at >= durations.size() || durations[at] == *r.violation->expected_duration) return false;
      durations[at] = *r.violation->expected_duration;
    }
    return false;
  } catch (const std::exception&) {
    return false;  // the projected state names what the domain does not have
  }
}

}  // namespace mba::reactive
