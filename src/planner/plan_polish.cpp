// Polishing the best plan between the search's phases: local search over
// the order of the agent's actions other than moves, as Or-opt does for
// routing problems. A beam keeps the most promising partial plans at each
// depth, and so misses a better plan that differs from the best one only by
// a task done later; moving a few consecutive actions elsewhere in the order
// finds many of those at the cost of re-timing one plan each.
//
// It runs only where MoveRelevance holds (one agent doing one thing at a
// time, straight moves the fastest, every other action at a place): there,
// an order of the other actions fixes the best plan for it, with a straight
// move to each action's place and each action started as early as it can
// (waiting for timed literals where it must). Each order is timed by the
// search's own steps (start and advance), so a polished plan is one the
// search could have found, separations and all.
#include <algorithm>

#include "planner/search_context.hpp"

namespace mba::planner {
namespace {

// Longest run of consecutive actions moved at once: a delivery's pick-up
// and hand-over with a Guard between them.
constexpr std::size_t kLongestRun = 3;

}  // namespace

std::optional<SearchContext::Node> SearchContext::start_when_possible(Node at, int action, pddl::Plan* plan,
                                                                      SearchOutcome& out) const {
  for (;;) {
    ++out.statistics.expanded;
    if (auto started = space_.start(at, static_cast<std::size_t>(action), space_.next_event(at))) {
      if (plan != nullptr) plan->steps.push_back(space_.step_of(*started));
      return space_.settle(std::move(*started));
    }
    // Not yet: wait for the next timed literal, if one is still to come.
    auto waited = space_.advance(at);
    if (!waited) return std::nullopt;
    at = std::move(*waited);
  }
}

std::optional<SearchContext::Node> SearchContext::run_in_order(Node at, std::span<const int> order, double bound,
                                                               std::vector<Node>* trail, pddl::Plan* plan,
                                                               SearchOutcome& out) const {
  const auto& places = *sequential_.locations();
  // The metric only grows (MoveRelevance needs that): a run already at the
  // bound cannot end below it.
  const auto take = [&](int action) {
    auto next = start_when_possible(std::move(at), action, plan, out);
    if (!next) return false;
    at = std::move(*next);
    return space_.objective(at, at.time) < bound - 1e-9;
  };
  for (const int a : order) {
    const int from = places.where(at.state, {});
    const int to = space_.move_relevance()->start_place(a);
    if (from != to) {
      const int move = from < 0 ? -1 : space_.move_relevance()->straight_move(from, to);
      if (move < 0 || !take(move)) return std::nullopt;
    }
    if (!take(a)) return std::nullopt;
    if (trail != nullptr) trail->push_back(at);
  }
  if (!space_.is_goal(at) || space_.objective(at, at.makespan) >= bound - 1e-9) return std::nullopt;
  return at;
}

void SearchContext::polish(std::stop_token stop, SearchOutcome& out) {
  if (!space_.move_relevance() || !out.best) return;
  std::vector<int> order;
  for (const auto& step : out.best->steps) {
    const auto a = task_.find_action(step.action, step.args);
    if (!a) return;
    if (!sequential_.locations()->is_move(*a)) order.push_back(*a);
  }
  const Node root = space_.initial_node();
  // trail[k]: the state after the first k actions of `order`, where a
  // changed order starts to differ.
  std::vector<Node> trail{root};
  if (!run_in_order(root, order, kUnreachable, &trail, nullptr, out)) return;

  std::vector<int> candidate;
  std::size_t tried = 0;
  for (bool improved = true; improved;) {
    improved = false;
    for (std::size_t length = 1; length <= kLongestRun && !improved; ++length)
      for (std::size_t from = 0; from + length <= order.size() && !improved; ++from)
        for (std::size_t to = 0; to + length <= order.size() && !improved; ++to) {
          if (to == from) continue;
          if (++tried % 32 == 0 && (budget_.must_stop(stop, out) || budget_.out_of_budget(out))) return;
          // The run [from, from + length) taken out and put back at `to`.
          candidate = order;
          const auto at = [&](std::size_t i) { return candidate.begin() + static_cast<std::ptrdiff_t>(i); };
          if (from < to)
            std::rotate(at(from), at(from + length), at(to + length));
          else
            std::rotate(at(to), at(from), at(from + length));
          const std::size_t same = std::min(from, to);
          if (!run_in_order(trail[same], std::span(candidate).subspan(same), out.best_objective, nullptr, nullptr, out))
            continue;
          order = candidate;
          trail.assign(1, root);
          pddl::Plan plan;
          const auto end = run_in_order(root, order, kUnreachable, &trail, &plan, out);
          if (!end) return;  // cannot be: the same order was just timed
          publish(std::move(plan), space_.objective(*end, end->makespan), out);
          improved = true;
        }
  }
}

}  // namespace mba::planner
