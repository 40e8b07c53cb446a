// The hill-climbing phase of the temporal search: FF's enforced hill
// climbing, with which POPF and OPTIC begin. From the best state so far, a
// breadth-first search over its helpful successors (and letting time pass)
// until a state that is strictly better by the count of the relaxed plan's
// actions; there it commits, forgets the rest, and climbs on. A best-first
// search by the same count keeps every sibling of every state it has seen
// in its queue: in domains with many agents and many moves (IPC 2002
// satellite, zenotravel, rovers) a plateau of a few steps then costs it
// thousands of states where breadth-first search from one state costs tens.
// It is incomplete (it commits), so a plateau it cannot leave ends it, and
// the next phase takes over.
#include "planner/hill_climb_phase.hpp"

#include <deque>

namespace mba::planner {

bool HillClimbPhase::run(SearchContext& search, bool /*last*/, std::stop_token stop, SearchOutcome& out) {
  if (!out.best && !stuck_) stuck_ = climb(search, stop, out) == PhaseEnd::RanDry;
  return false;
}

PhaseEnd HillClimbPhase::race(SearchContext& search, std::stop_token stop, SearchOutcome& out) {
  const PhaseEnd end = climb(search, stop, out);
  stuck_ = end == PhaseEnd::RanDry;
  return end;
}

PhaseEnd HillClimbPhase::climb(SearchContext& search, std::stop_token stop, SearchOutcome& out) {
  using Node = SearchContext::Node;
  const TimedStates& space = search.space();
  StateEvaluator& evaluator = search.evaluator();
  SearchBudget& budget = search.budget();

  constexpr Guidance kGuidance = Guidance::ActionsWithPending;
  std::vector<Node> nodes;  // every state generated: the plans' steps
  // States already expanded are not expanded again, on any plateau. States
  // queued count only on their own plateau: one left in the queue when the
  // climb moved on must not shut out the same state reached from there (a
  // refuel started while a passenger got off, and the same refuel started
  // after, meet in one state).
  SeenCosts expanded;
  SeenCosts queued;
  const auto improves = [&](double bound) { return bound < out.best_objective - 1e-9; };

  std::optional<Node> root = search.root_to_search(nodes, out);
  if (!root) return PhaseEnd::Stopped;
  nodes.push_back(std::move(*root));
  // Lazily evaluated, as in the best-first phases: a state is evaluated
  // when it is taken from the queue, and its helpful successors are those
  // of the relaxed plan just computed for it.
  std::deque<int> plateau{0};
  double climbed_to = kUnreachable;
  int base = 0;  // the state the current plateau is searched from
  // Helpful actions only, until a plateau has no way out by them; then the
  // same plateau once more with every action (FF's fallback, one plateau at
  // a time): the relaxation does not follow how much an effect changes,
  // and the helpful flight may need more fuel than a refuel gives.
  bool every_action = false;
  std::vector<Node> successors;
  for (;;) {
    if (plateau.empty()) {
      if (every_action) return PhaseEnd::RanDry;
      every_action = true;
      expanded = SeenCosts{};
      queued = SeenCosts{};
      climbed_to = kUnreachable;
      plateau.push_back(base);
    }
    if (budget.must_stop(stop, out) || budget.out_of_budget(out) || budget.past_phase_share(out))
      return PhaseEnd::Stopped;
    const int index = plateau.front();
    plateau.pop_front();
    Node& stored = nodes[static_cast<std::size_t>(index)];
    std::string k = space.key(stored, stored.waited, true);
    if (queued.beaten(stored.waited, k, stored.cost) || !expanded.improved_by(stored.waited, k, stored.cost)) continue;
    expanded.keep_cheapest(stored.waited, k, stored.cost);
    if (!evaluator.evaluate(stored) || !improves(stored.bound)) continue;
    const double h = SearchContext::heuristic(stored, kGuidance);
    if (h < climbed_to) {
      // Out of the plateau (or at the base of a new search): climb on from here.
      if (index != base) every_action = false;
      climbed_to = h;
      base = index;
      plateau.clear();
      queued = SeenCosts{};
    }
    const Node node = stored;
    search.expand_from(node, index, successors, out);
    for (auto& s : successors) {
      if (space.is_goal(s)) {
        if (!improves(space.objective(s, s.makespan))) continue;
        search.record_plan(nodes, s, out);
        return PhaseEnd::Stopped;
      }
      if (!every_action && !evaluator.is_helpful(s)) continue;
      k = space.key(s, s.waited, true);
      if (!expanded.improved_by(s.waited, k, s.cost) || !queued.improved_by(s.waited, k, s.cost)) continue;
      queued.keep_cheapest(s.waited, k, s.cost);
      s.preferred = true;
      nodes.push_back(std::move(s));
      plateau.push_back(static_cast<int>(nodes.size()) - 1);
    }
  }
}

}  // namespace mba::planner
