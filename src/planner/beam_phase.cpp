// The beam phase of the temporal search: breadth-first by happenings, keeping
// at each depth only the `width` states with the best admissible bound. It
// is incomplete, but its cost is width × depth, and with the earliest-time
// dominance of the state keys it works like a dynamic programme over the
// most promising part of the space: on one-robot problems, where the order
// of many tasks decides the makespan, it improves a first plan far sooner
// than best-first search, whose queue fills with states that differ only in
// the order of the tasks already done.
#include "planner/beam_phase.hpp"

#include <algorithm>
#include <unordered_map>

namespace mba::planner {
namespace {

using Clock = std::chrono::steady_clock;

std::size_t width_that_fits(const SearchOptions& options, std::size_t wanted, const BeamCost& last,
                            const SearchOutcome& out) {
  // A beam's work grows with its width, and one cut off by the deadline (or
  // the expansion budget) gives nothing: the widest that should still fit,
  // by the rate of the last one, runs instead; none when that is no wider.
  if (last.width == 0 || last.expanded == 0) return wanted;
  constexpr double kMargin = 0.85;
  double fits = static_cast<double>(wanted);
  // With a budget of expansions (deterministic runs), the clock plays no part.
  if (options.max_expansions > 0) {
    const double left = static_cast<double>(options.max_expansions) - static_cast<double>(out.statistics.expanded);
    fits = std::min(fits, kMargin * left / static_cast<double>(last.expanded) * static_cast<double>(last.width));
  } else if (options.deadline != Clock::time_point::max() && last.seconds > 0.0) {
    const double left = std::chrono::duration<double>(options.deadline - Clock::now()).count();
    fits = std::min(fits, kMargin * left / last.seconds * static_cast<double>(last.width));
  }
  const auto width = static_cast<std::size_t>(std::max(0.0, fits));
  return width > last.width ? width : 0;
}

bool settles_where_seen(const TimedStates& space, const TimedNode& node, const SeenCosts& seen) {
  // A state whose only way on is to let its actions end (nothing can start
  // meanwhile) is as good as the state it comes to rest in. If that one is
  // already kept more cheaply (a Goto back to where the robot just was),
  // the beam has no use for it: without this look-ahead such moves, cheap
  // by every bound, can fill a narrow beam until nothing new is left. (Where
  // every action is the agent's, expand() has settled its successors.)
  if (node.pending.empty()) return false;  // at rest already: the duplicate check has seen it
  std::vector<TimedNode> starts;
  TimedNode at = node;
  while (!at.pending.empty()) {
    starts.clear();
    space.start_successors(at, starts);
    if (!starts.empty()) return false;
    auto next = space.advance(at);
    if (!next) return false;
    at = std::move(*next);
  }
  return !seen.improved_by(false, space.key(at, false), space.objective(at, at.time));
}

struct Candidate {
  double rank;
  std::string key;
  TimedNode node;
};
struct Kept {
  int index;  // into the search's nodes
  std::string key;
};

// The next layer: the layer's candidates best first by the cheap bound,
// each taken only once the relaxed planning graph has seen that it can
// still meet every window, so that states about to miss a Guard do not
// crowd out the ones that can make it. False when one was left out.
bool keep_the_best(SearchContext& search, std::vector<Candidate>& candidates, std::size_t width, SeenCosts& seen,
                   std::vector<TimedNode>& nodes, std::vector<Kept>& layer, const SearchOutcome& out) {
  const auto improves = [&](double bound) { return bound < out.best_objective - 1e-9; };
  std::vector<std::pair<double, std::size_t>> order;  // (rank, candidate), a heap
  for (std::size_t i = 0; i < candidates.size(); ++i) order.emplace_back(candidates[i].rank, i);
  std::ranges::make_heap(order, std::greater<>{});
  layer.clear();
  while (!order.empty() && layer.size() < width) {
    std::ranges::pop_heap(order, std::greater<>{});
    Candidate& c = candidates[order.back().second];
    order.pop_back();
    if (settles_where_seen(search.space(), c.node, seen) || !search.evaluator().evaluate(c.node) ||
        !improves(c.node.bound))
      continue;
    // Only what the beam keeps dominates later states: one it drops must
    // not shut out the same state reached later by another path.
    seen.keep_cheapest(c.node.waited, c.key, c.node.cost);
    layer.push_back(Kept{static_cast<int>(nodes.size()), std::move(c.key)});
    nodes.push_back(std::move(c.node));
  }
  return order.empty();
}

bool search_beam(SearchContext& search, std::size_t width, std::stop_token stop, SearchOutcome& out) {
  using Node = SearchContext::Node;
  const TimedStates& space = search.space();
  StateEvaluator& evaluator = search.evaluator();
  SearchBudget& budget = search.budget();
  std::vector<Node> nodes;  // the states kept, for the plans' steps
  SeenCosts seen;
  const auto improves = [&](double bound) { return bound < out.best_objective - 1e-9; };

  std::optional<Node> start = search.root_to_search(nodes, out);
  if (!start) return true;
  Node& root = *start;
  if (!evaluator.evaluate(root)) return true;
  std::vector<Kept> layer{{0, space.key(root, false)}};
  nodes.push_back(std::move(root));
  std::vector<Candidate> candidates;
  std::unordered_map<std::string, std::size_t> in_layer;  // key -> candidate
  std::vector<Node> successors;
  bool complete = true;
  while (!layer.empty()) {
    candidates.clear();
    in_layer.clear();
    for (const Kept& kept : layer) {
      if (budget.must_stop(stop, out) || budget.out_of_budget(out)) return false;
      // Taken out: expanding adds to `nodes`, and once expanded a kept state
      // is only a step of the plans through it (which keeps memory at
      // width × depth steps, not states).
      Node& stored = nodes[static_cast<std::size_t>(kept.index)];
      Node node = std::move(stored);
      stored.parent = node.parent;
      stored.action = node.action;
      stored.start = node.start;
      stored.duration = node.duration;
      if (seen.beaten(node.waited, kept.key, node.cost)) continue;  // a cheaper way to it was kept since
      if (!improves(node.bound)) continue;  // evaluated when the beam took it; the best plan may be better now
      search.expand_from(node, kept.index, successors, out);
      for (auto& s : successors) {
        if (space.is_goal(s)) {
          // Even for a first plan the beam goes on to its end, which its
          // width bounds: the shallowest goal is not the quickest plan.
          if (improves(space.objective(s, s.makespan))) search.record_plan(nodes, s, out);
          continue;
        }
        std::string k = space.key(s, s.waited);
        if (!seen.improved_by(s.waited, k, s.cost)) continue;
        const double rank = evaluator.cheap_bound(s);
        if (!improves(rank)) continue;
        // A state reached twice in this layer: the cheaper one stays.
        const auto [at, fresh] = in_layer.try_emplace(k, candidates.size());
        if (fresh) {
          candidates.push_back(Candidate{rank, std::move(k), std::move(s)});
        } else if (Candidate& other = candidates[at->second]; s.cost < other.node.cost - 1e-9) {
          other.rank = rank;
          other.node = std::move(s);
        }
      }
    }
    // A beam that never left a state out has searched the whole space.
    if (!keep_the_best(search, candidates, width, seen, nodes, layer, out)) complete = false;
  }
  return complete;
}

}  // namespace

bool BeamPhase::run(SearchContext& search, bool /*last*/, std::stop_token stop, SearchOutcome& out) {
  BeamCost& last = search.last_beam();
  const std::size_t width = width_that_fits(search.options(), width_, last, out);
  if (width == 0) return false;
  const auto began = Clock::now();
  const std::size_t expanded = out.statistics.expanded;
  const bool complete = search_beam(search, width, stop, out);
  last =
      BeamCost{width, std::chrono::duration<double>(Clock::now() - began).count(), out.statistics.expanded - expanded};
  return complete;
}

}  // namespace mba::planner
