#include "planner/state_evaluator.hpp"

#include <algorithm>

#include "planner/deadline_check.hpp"
#include "planner/window_tour.hpp"

namespace mba::planner {

StateEvaluator::StateEvaluator(const pddl::GroundTask& task, const SequentialBound& sequential,
                               const TimedStates& space)
    : task_(task), sequential_(sequential), space_(space), relaxation_(task) {
  // One agent's windows are window_work_ahead's, travel included.
  if (!space.one_agent())
    if (ResourceDeadlines check(task); check.active()) resource_deadlines_.emplace(std::move(check));
}

double StateEvaluator::window_work_ahead(const TimedNode& node, std::span<const ScheduledEnd> pending,
                                         std::span<const int> required) const {
  // The relaxed planning graph fits each one-at-a-time action into its
  // windows alone; whether all of them fit, one after another, it cannot see.
  const auto& locations = sequential_.locations();
  std::vector<DeadlineJob> deadlines;
  std::vector<TourJob> tour;
  for (const int a : required) {
    const double deadline = relaxation_.latest_end(a);
    if (deadline == kUnreachable) continue;
    const auto& action = task_.actions[static_cast<std::size_t>(a)];
    // An undefined duration (NaN) counts as none, which keeps the check a relaxation.
    const double duration = std::max(0.0, action.duration.evaluate(node.state.values));
    deadlines.push_back(DeadlineJob{relaxation_.relaxed_start(a), duration, deadline});
    if (locations)
      for (const auto& l : action.at_start.literals)
        if (l.positive && locations->place_of_atom(l.atom) >= 0)
          tour.push_back(TourJob{locations->place_of_atom(l.atom), deadlines.back().duration, a});
  }
  if (deadlines.size() < 2) return 0.0;
  const int place = locations ? locations->where(node.state, pending) : -1;
  if (place >= 0 && tour.size() == deadlines.size()) {
    // Travel between the places counts too: the agent goes from one to the
    // next. The most urgent few are enough for a bound that stays cheap.
    constexpr std::size_t kMostUrgent = 6;
    if (tour.size() > kMostUrgent) {
      std::ranges::sort(tour, {}, [&](const TourJob& j) { return relaxation_.latest_end(j.action); });
      tour.resize(kMostUrgent);
    }
    return earliest_tour_end(*locations, place, sequential_.busy_for(node.time, pending), tour,
                             [&](int action, double arrival, double duration) {
                               return relaxation_.fit_in_windows(static_cast<std::size_t>(action), arrival, duration);
                             });
  }
  return deadlines_can_be_met(std::move(deadlines), 0.0) ? 0.0 : kUnreachable;
}

bool StateEvaluator::evaluate(TimedNode& node) {
  const std::vector<ScheduledEnd> pending = space_.scheduled_ends(node);
  if (space_.move_relevance()) space_.move_relevance()->usable_actions(node.state, node.next_til, pending, usable_);
  const RelaxedEstimate e = relaxation_.estimate(node.state, node.time, pending, node.next_til, usable_);
  if (e.dead_end()) return false;
  if (resource_deadlines_ && !resource_deadlines_->can_be_met(node.state, node.time, pending, relaxation_))
    return false;
  std::vector<int> required;
  const double one_at_a_time = sequential_.estimate(node.state, node.time, pending, &required);
  const double windows = window_work_ahead(node, pending, required);
  if (windows == kUnreachable) return false;
  const double lower = std::max({e.earliest_goal, windows, one_at_a_time});
  node.h = std::max(lower, e.relaxed_plan);
  node.h_actions = e.relaxed_actions;
  const double makespan_bound = std::max(node.makespan, node.time + lower);
  node.bound = space_.metric_monotone() ? space_.objective(node, makespan_bound) : -kUnreachable;
  node.cost = space_.objective(node, node.time);
  return true;
}

double StateEvaluator::cheap_bound(const TimedNode& node) const {
  const double still = sequential_.estimate(node.state, node.time, space_.scheduled_ends(node));
  return space_.objective(node, std::max(node.makespan, node.time + still));
}

}  // namespace mba::planner
