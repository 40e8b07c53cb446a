#include "planner/resource_deadlines.hpp"

#include <algorithm>
#include <cmath>

#include "planner/achievers.hpp"
#include "planner/unit_resources.hpp"

namespace mba::planner {
namespace {

constexpr std::size_t kMaxResources = 64;

// The union of sorted interval lists, sorted and disjoint.
std::vector<OpenInterval> merged(std::vector<OpenInterval> intervals) {
  std::ranges::sort(intervals, {}, &OpenInterval::open);
  std::vector<OpenInterval> out;
  for (const auto& i : intervals) {
    if (!out.empty() && i.open <= out.back().close)
      out.back().close = std::max(out.back().close, i.close);
    else
      out.push_back(i);
  }
  return out;
}

}  // namespace

ResourceDeadlines::ResourceDeadlines(const pddl::GroundTask& task) {
  auto units = find_unit_resources(task);
  if (units.size() > kMaxResources) units.resize(kMaxResources);
  const std::vector<char> clock = task.clock_atoms();
  holds_.assign(task.actions.size(), 0);
  bool some_window = false;
  for (std::size_t r = 0; r < units.size(); ++r) {
    Resource resource;
    for (const int a : units[r].actions) {
      holds_[static_cast<std::size_t>(a)] |= std::uint64_t{1} << r;
      // One window the action needs throughout is enough: the others only
      // narrow it, and a wider window keeps the check a relaxation.
      const auto& over_all = task.actions[static_cast<std::size_t>(a)].over_all.literals;
      const auto window = std::ranges::find_if(
          over_all, [&](const pddl::Literal& l) { return l.positive && clock[static_cast<std::size_t>(l.atom)] != 0; });
      if (window == over_all.end())
        resource.always_open = true;
      else if (std::ranges::find(resource.window_atoms, window->atom) == resource.window_atoms.end())
        resource.window_atoms.push_back(window->atom);
    }
    some_window = some_window || !resource.always_open;
    resources_.push_back(std::move(resource));
  }
  if (!some_window) return;

  std::vector<std::vector<int>> achievers = achievers_by_atom(task);
  // A goal that a timed literal gives may come without any action.
  std::vector<char> by_til(task.atom_names.size(), 0);
  for (const auto& t : task.timed_literals)
    if (t.positive) by_til[static_cast<std::size_t>(t.atom)] = 1;
  std::vector<char> used(task.actions.size(), 0);
  for (const auto& l : task.goal.literals) {
    if (!l.positive || by_til[static_cast<std::size_t>(l.atom)] != 0) continue;
    auto& by = achievers[static_cast<std::size_t>(l.atom)];
    std::ranges::sort(by);
    by.erase(std::unique(by.begin(), by.end()), by.end());
    // Only goals whose every achiever holds a resource, and no action
    // counted for two of them: else the work would be counted twice.
    if (by.empty() || std::ranges::any_of(by, [&](int a) {
          return holds_[static_cast<std::size_t>(a)] == 0 || used[static_cast<std::size_t>(a)] != 0;
        }))
      continue;
    Job job{l.atom, by, 0, kUnreachable};
    for (const int a : by) {
      used[static_cast<std::size_t>(a)] = 1;
      job.resources |= holds_[static_cast<std::size_t>(a)];
      // A duration that fluents change may be shorter later: it counts as
      // none, as an undefined one does, which keeps the check a relaxation.
      const auto& duration = task.actions[static_cast<std::size_t>(a)].duration;
      job.duration = std::min(
          job.duration, duration.is_constant() && !std::isnan(duration.value) ? std::max(0.0, duration.value) : 0.0);
    }
    jobs_.push_back(std::move(job));
  }
  open_.resize(resources_.size());
}

bool ResourceDeadlines::can_be_met(const pddl::State& state, double now, std::span<const ScheduledEnd> pending,
                                   const TemporalRelaxation& relaxation) const {
  due_.clear();
  std::uint64_t needed = 0;
  bool some_deadline = false;
  for (const auto& job : jobs_) {
    if (state.atoms[static_cast<std::size_t>(job.atom)]) continue;
    if (std::ranges::any_of(pending,
                            [&](const ScheduledEnd& p) { return std::ranges::binary_search(job.achievers, p.action); }))
      continue;  // under way
    ResourceJob due{kUnreachable, job.duration, -kUnreachable, job.resources};
    // Every achiever counts for the deadline, even one the graph did not
    // reach: it may stop at the last goal fact, before the later achievers,
    // and one of them may still be the one that fits.
    for (const int a : job.achievers) {
      due.release = std::min(due.release, relaxation.relaxed_start(a));
      due.deadline = std::max(due.deadline, relaxation.latest_end(a));
    }
    if (due.release == kUnreachable) continue;  // the relaxation's own dead ends are its to report
    some_deadline = some_deadline || due.deadline != kUnreachable;
    needed |= due.resources;
    due_.push_back(due);
  }
  if (due_.empty()) return true;
  bool some_closes = some_deadline;
  for (std::size_t r = 0; r < resources_.size(); ++r) {
    auto& open = open_[r];
    open.clear();
    if (((needed >> r) & 1U) == 0) continue;
    // Busy until what it does now ends.
    double free_from = 0.0;
    for (const auto& p : pending)
      if ((holds_[static_cast<std::size_t>(p.action)] >> r) & 1U) free_from = std::max(free_from, p.time - now);
    if (resources_[r].always_open) {
      open.push_back(OpenInterval{free_from, kUnreachable});
      continue;
    }
    std::vector<OpenInterval> all;
    for (const int atom : resources_[r].window_atoms)
      for (const auto& w : relaxation.windows(atom))
        if (w.close > free_from) all.push_back(OpenInterval{std::max(w.open, free_from), w.close});
    open = merged(std::move(all));
    some_closes = true;
  }
  return !some_closes || work_fits_in_windows(due_, open_);
}

}  // namespace mba::planner
