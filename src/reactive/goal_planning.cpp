#include "reactive/goal_planning.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <map>
#include <set>

#include "reactive/goal_choice.hpp"

namespace mba::reactive {
namespace {

double cpu_now() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

std::string names(const std::vector<Goal>& goals) {
  std::string out;
  for (const auto& g : goals) out += fmt::format("{}{}", out.empty() ? "" : ", ", g.id);
  return out.empty() ? "none" : out;
}

// A goal with a deadline as the choice sees it: a goal of its own, or one
// member of a combined goal (`top` its index among the goals with a deadline).
struct Atom {
  const Goal* goal = nullptr;
  std::size_t top = 0;
};

// One call of plan_for_goals: its planner calls and what they found.
class GoalPlanning {
 public:
  GoalPlanning(const pddl::Domain& domain, planner::Planner& planner, const GoalPlanningRequest& request,
               std::stop_token stop)
      : domain_(domain), planner_(planner), request_(request), stop_(std::move(stop)) {
    has_fast_ = !request.at_top_speed && !request.now.at_top_speed.empty();
    if (has_fast_) speed_note_ = " even at the robot's top speed";
    alone_note_ =
        has_fast_ ? "no plan reaches it, even alone and at the robot's top speed" : "no plan reaches it, even alone";
    for (const Goal& g : request.goals) (g.deadline ? timed_ : patient_).push_back(&g);
  }

  GoalPlan run() {
    const bool all_first = !request_.known_conflict || timed_.empty();
    if (all_first && (plan_with_either_speed(request_.goals, true) || gave_up())) return finish();
    if (timed_.empty()) return stuck();
    std::vector<Atom> atoms = atoms_to_choose();
    std::vector<ChoiceItem> items;
    for (const Atom& a : atoms)
      items.push_back({a.goal->priority, *a.goal->deadline, a.goal == timed_[a.top] ? -1 : static_cast<int>(a.top)});
    const GoalChoice choice = choose_goals(
        items,
        [&](ItemSet set) -> std::optional<Fit> {
          const Fit fit = check(goals_of(atoms, set));
          if (gave_up()) return std::nullopt;
          return fit;
        },
        kExactChoice);
    if (choice.gave_up) return finish();
    out_.exact_choice = choice.exact && !out_.budget_spent;
    const std::vector<Goal> kept = goals_of(atoms, choice.keep);
    for (std::size_t i = 0; i < atoms.size(); ++i) {
      const ItemSet b = ItemSet{1} << i;
      const bool never_checked = unchecked_.contains(ids_of(goals_of(atoms, b)));
      if ((choice.unreachable & b) != 0 && never_checked)
        out_.suspended.push_back(
            {*atoms[i].goal, "the choice's budget was spent before a plan for it alone was tried"});
      else if ((choice.unreachable & b) != 0)
        out_.unreachable.push_back({*atoms[i].goal, alone_note_});
      else if ((choice.keep & b) == 0)
        out_.suspended.push_back(
            {*atoms[i].goal, fmt::format("it cannot be met together with {}{}", names(kept), speed_note_)});
    }
    return plan_kept_with_the_patient(kept);
  }

 private:
  bool gave_up() const { return out_.planner_failed || out_.cancelled; }

  bool budget_spent() const {
    const bool states = request_.choice_states > 0 && checks_generated_ >= request_.choice_states;
    const bool time = request_.choice_time_limit.count() > 0 &&
                      std::chrono::steady_clock::now() - started_ >= request_.choice_time_limit;
    return states || time;
  }

  static std::vector<std::string> ids_of(const std::vector<Goal>& goals) {
    std::vector<std::string> ids;
    for (const Goal& g : goals) ids.push_back(g.id);
    std::ranges::sort(ids);
    return ids;
  }

  // One call; nullopt when the planner itself failed or was cancelled.
  std::optional<planner::PlanResult> attempt(bool fast, const std::vector<Goal>& subset) {
    const pddl::Problem problem = make_problem(domain_, request_.now, subset, fast || request_.at_top_speed);
    planner::PlanRequest call{&domain_, &problem, request_.time_limit, request_.anytime, request_.max_expansions};
    planner::PlanResult r = planner_.plan(call, stop_);
    ++out_.calls;
    out_.expanded += r.statistics.expanded;
    out_.generated += r.statistics.generated;
    if (!r.has_plan()) ++out_.failures;
    if (r.status == planner::PlanStatus::Cancelled) {
      out_.cancelled = true;
      return std::nullopt;
    }
    if (r.status == planner::PlanStatus::Failed) {
      out_.planner_failed = true;
      out_.summary = r.message;
      return std::nullopt;
    }
    return r;
  }

  // The event log's line for the adopted plan, `what` it is for.
  std::string summary_of(const std::string& what, planner::PlanStatus status) const {
    return fmt::format("{} steps for {}, makespan {:.1f} s ({}{})", out_.plan.steps.size(), what, out_.makespan,
                       planner::to_string(status), out_.at_top_speed ? ", at top speed" : "");
  }

  void adopt(planner::PlanResult& r, const std::vector<Goal>& subset, bool at_top_speed) {
    out_.found = true;
    out_.at_top_speed = at_top_speed;
    out_.plan = std::move(*r.plan);
    out_.makespan = r.makespan;
    out_.kept = subset;
    out_.summary = summary_of(names(out_.kept), r.status);
  }

  bool plan_with_either_speed(const std::vector<Goal>& subset, bool keep) { return fit_of(subset, keep) != Fit::No; }

  // How a plan meets `subset`: at the average speed, else at the top speed;
  // adopted when `keep` (a check of the choice only looks).
  // A check of the choice; past its budget it is not tried: "not known to fit".
  Fit check(const std::vector<Goal>& subset) {
    const std::vector<std::string> ids = ids_of(subset);
    if (const auto it = looked_.find(ids); it != looked_.end()) return it->second;
    if (budget_spent()) {
      out_.budget_spent = true;
      unchecked_.insert(ids);
      return Fit::No;
    }
    const std::size_t before = out_.generated;
    const Fit fit = fit_of(subset, false);
    checks_generated_ += out_.generated - before;
    return fit;
  }

  Fit fit_of(const std::vector<Goal>& subset, bool keep) {
    const std::vector<std::string> ids = ids_of(subset);
    if (const auto it = looked_.find(ids); it != looked_.end() && (!keep || it->second == Fit::No)) return it->second;
    const Fit fit = fit_now(subset, keep);
    if (!gave_up()) looked_[ids] = fit;
    return fit;
  }

  Fit fit_now(const std::vector<Goal>& subset, bool keep) {
    if (subset.empty()) {
      if (keep) {
        out_.found = true;
        out_.summary = "no goal left";
      }
      return Fit::Yes;
    }
    for (const bool fast : {false, true}) {
      if (fast && (!has_fast_ || gave_up())) break;
      auto r = attempt(fast, subset);
      if (!r || !r->has_plan()) continue;
      if (keep) adopt(*r, subset, fast);
      return fast ? Fit::OnlyAtTopSpeed : Fit::Yes;
    }
    return Fit::No;
  }

  // The goals with a deadline to choose among, as atoms; the goal of a
  // failed action (its whole combination) is set aside first.
  std::vector<Atom> atoms_to_choose() {
    std::vector<Atom> atoms;
    for (std::size_t t = 0; t < timed_.size(); ++t) {
      const Goal& g = *timed_[t];
      const bool failed =
          request_.drop_first && (g.id == *request_.drop_first ||
                                  std::ranges::find(g.members, *request_.drop_first, &Goal::id) != g.members.end());
      if (failed) {
        out_.suspended.push_back({g, request_.drop_reason});
        continue;
      }
      if (g.members.empty()) atoms.push_back({&g, t});
      for (const Goal& m : g.members) atoms.push_back({&m, t});
    }
    return atoms;
  }

  // The goals with a deadline a set of atoms makes: a combined goal whole
  // when all its members are in, the member alone when one is.
  std::vector<Goal> goals_of(const std::vector<Atom>& atoms, ItemSet set) const {
    std::vector<Goal> out;
    for (std::size_t t = 0; t < timed_.size(); ++t) {
      std::vector<const Goal*> in;
      std::size_t of = 0;
      for (std::size_t i = 0; i < atoms.size(); ++i) {
        if (atoms[i].top != t) continue;
        ++of;
        if ((set & (ItemSet{1} << i)) != 0) in.push_back(atoms[i].goal);
      }
      if (in.empty()) continue;
      if (in.size() == of) {
        out.push_back(*timed_[t]);
      } else {
        for (const Goal* g : in) out.push_back(*g);
      }
    }
    return out;
  }

  // The kept goals with those without a deadline, in the order the goals
  // came; those wait for a later call when no plan fits them in yet.
  GoalPlan plan_kept_with_the_patient(const std::vector<Goal>& kept) {
    std::vector<Goal> subset;
    for (const Goal& g : request_.goals) {
      const bool in = !g.deadline || std::ranges::find(kept, g.id, &Goal::id) != kept.end();
      if (in) subset.push_back(g);
    }
    for (const Goal& g : kept)
      if (std::ranges::find(subset, g.id, &Goal::id) == subset.end()) subset.push_back(g);  // a member alone
    if (plan_with_either_speed(subset, true) || gave_up()) return finish();
    std::vector<Goal> patient;
    for (const Goal* g : patient_) patient.push_back(*g);
    if (!patient.empty()) {
      const bool plannable = plan_with_either_speed(patient, false);
      if (gave_up()) return finish();
      if (!plannable) return stuck();
    }
    if (plan_with_either_speed(kept, true)) {
      out_.summary += fmt::format("; {} wait: no plan fits them in yet", names(patient));
    } else if (!gave_up() && kept.empty()) {
      out_.summary = "no goal can be met";
    }
    return finish();
  }

  GoalPlan stuck() {
    out_.stuck = true;
    out_.suspended.clear();  // the goals with a deadline are not what stands in the way
    out_.unreachable.clear();
    std::vector<Goal> patient;
    for (const Goal* g : patient_) patient.push_back(*g);
    out_.summary = fmt::format("no plan for {}, which have no deadline: the state or the planner is at fault",
                               patient.empty() ? "the goals with a deadline" : names(patient));
    return finish();
  }

  // The seconds of the plan in which no step runs: where it waits.
  double idle_seconds() const {
    std::vector<std::pair<double, double>> spans;
    for (const auto& step : out_.plan.steps) spans.emplace_back(step.time, step.time + step.duration.value_or(0.0));
    std::ranges::sort(spans);
    double busy = 0.0;
    double reached = 0.0;
    for (const auto& [from, to] : spans) {
      busy += std::max(0.0, to - std::max(from, reached));
      reached = std::max(reached, to);
    }
    return out_.makespan - busy;
  }

  // The plan made again with the spare-time goals, taken when it ends no
  // later. A plan that never waits has no time to spare; with no goal at
  // all, every moment is spare.
  void use_spare_time() {
    const std::vector<Goal>& spare = request_.now.spare_time;
    const bool idle = out_.kept.empty() && out_.plan.steps.empty();
    if (spare.empty() || !out_.found || gave_up() || (!idle && idle_seconds() < kSpareTimeSlack)) return;
    std::vector<Goal> with = out_.kept;
    with.insert(with.end(), spare.begin(), spare.end());
    const std::string summary = out_.summary;
    auto r = attempt(out_.at_top_speed, with);
    if (out_.planner_failed) {  // the plan stands; only the try failed
      out_.planner_failed = false;
      out_.summary = summary;
      return;
    }
    if (r && !r->has_plan()) --out_.failures;
    if (!r || !r->has_plan() || (!idle && r->makespan > out_.makespan + kSpareTimeSlack)) return;
    out_.plan = std::move(*r->plan);
    out_.makespan = r->makespan;
    for (const Goal& g : spare) out_.spare_time.push_back(g.id);
    const std::string what = idle ? fmt::format("{}, with no goal to wait for", names(spare))
                                  : fmt::format("{}, and {} in time it would wait", names(out_.kept), names(spare));
    out_.summary = summary_of(what, r->status);
  }

  GoalPlan finish() {
    use_spare_time();
    if (!out_.found && out_.summary.empty()) out_.summary = out_.cancelled ? "cancelled by a newer event" : "no plan";
    if (out_.budget_spent) out_.summary += "; the choice's budget was spent: it kept the best set known to fit";
    out_.cpu_seconds = cpu_now() - cpu_start_;
    return std::move(out_);
  }

  const pddl::Domain& domain_;
  planner::Planner& planner_;
  const GoalPlanningRequest& request_;
  std::stop_token stop_;
  bool has_fast_ = false;
  std::string speed_note_;
  std::string alone_note_;
  std::map<std::vector<std::string>, Fit> looked_;  // the checks' answers, by the goals' ids
  std::set<std::vector<std::string>> unchecked_;    // checks the budget left untried
  std::size_t checks_generated_ = 0;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  std::vector<const Goal*> timed_;
  std::vector<const Goal*> patient_;
  GoalPlan out_;
  double cpu_start_ = cpu_now();
};

}  // namespace

GoalPlan plan_for_goals(const pddl::Domain& domain, planner::Planner& planner, const GoalPlanningRequest& request,
                        std::stop_token stop) {
  return GoalPlanning(domain, planner, request, std::move(stop)).run();
}

}  // namespace mba::reactive
