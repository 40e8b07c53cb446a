// The beam phase of the temporal search: breadth-first by happenings, keeping
// at each depth only the `width` states with the best admissible bound. It
// is incomplete, but its cost is width × depth, and with the earliest-time
// dominance of the state keys it works like a dynamic programme over the
// most promising part of the space: on one-robot problems, where the order
// of many tasks decides the makespan, it improves a first plan far sooner
// than best-first search, whose queue fills with states that differ only in
// the order of the tasks already done.
#include <algorithm>
#include <unordered_map>

#include "planner/temporal_search.hpp"

namespace mba::planner {

bool TemporalSearch::settles_where_seen(const Node& node, const SeenCosts& seen) const {
  // A state whose only way on is to let its actions end (nothing can start
  // meanwhile) is as good as the state it comes to rest in. If that one is
  // already kept more cheaply (a Goto back to where the robot just was),
  // the beam has no use for it: without this look-ahead such moves, cheap
  // by every bound, can fill a narrow beam until nothing new is left. (Where
  // every action is the agent's, expand() has settled its successors.)
  if (node.pending.empty()) return false;  // at rest already: the duplicate check has seen it
  std::vector<Node> starts;
  Node at = node;
  while (!at.pending.empty()) {
    starts.clear();
    space_.start_successors(at, starts);
    if (!starts.empty()) return false;
    auto next = space_.advance(at);
    if (!next) return false;
    at = std::move(*next);
  }
  return !seen.improved_by(false, space_.key(at, false), space_.objective(at, at.time));
}

bool TemporalSearch::run_beam(std::size_t width, std::stop_token stop, SearchOutcome& out) {
  struct Candidate {
    double rank;
    std::string key;
    Node node;
  };
  struct Kept {
    int index;  // into `nodes`
    std::string key;
  };
  std::vector<Node> nodes;  // the states kept, for the plans' steps
  SeenCosts seen;
  const auto improves = [&](double bound) { return bound < out.best_objective - 1e-9; };

  std::optional<Node> start = root_to_search(nodes, out);
  if (!start) return true;
  Node& root = *start;
  if (!evaluator_.evaluate(root)) return true;
  std::vector<Kept> layer{{0, space_.key(root, false)}};
  nodes.push_back(std::move(root));
  std::vector<Candidate> candidates;
  std::unordered_map<std::string, std::size_t> in_layer;  // key -> candidate
  std::vector<std::pair<double, std::size_t>> order;      // (rank, candidate), a heap
  std::vector<Node> successors;
  bool complete = true;
  while (!layer.empty()) {
    candidates.clear();
    in_layer.clear();
    for (const Kept& kept : layer) {
      if (budget_.must_stop(stop, out) || budget_.out_of_budget(out)) return false;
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
      expand_from(node, kept.index, successors, out);
      for (auto& s : successors) {
        if (space_.is_goal(s)) {
          // Even for a first plan the beam goes on to its end, which its
          // width bounds: the shallowest goal is not the quickest plan.
          if (improves(space_.objective(s, s.makespan))) record_plan(nodes, s, out);
          continue;
        }
        std::string k = space_.key(s, s.waited);
        if (!seen.improved_by(s.waited, k, s.cost)) continue;
        const double rank = evaluator_.cheap_bound(s);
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
    // Best first by the cheap bound; each taken only once the relaxed
    // planning graph has seen that it can still meet every window, so that
    // states about to miss a Guard do not crowd out the ones that can make it.
    order.clear();
    for (std::size_t i = 0; i < candidates.size(); ++i) order.emplace_back(candidates[i].rank, i);
    std::ranges::make_heap(order, std::greater<>{});
    layer.clear();
    while (!order.empty() && layer.size() < width) {
      std::ranges::pop_heap(order, std::greater<>{});
      Candidate& c = candidates[order.back().second];
      order.pop_back();
      if (settles_where_seen(c.node, seen) || !evaluator_.evaluate(c.node) || !improves(c.node.bound)) continue;
      // Only what the beam keeps dominates later states: one it drops must
      // not shut out the same state reached later by another path.
      seen.keep_cheapest(c.node.waited, c.key, c.node.cost);
      layer.push_back(Kept{static_cast<int>(nodes.size()), std::move(c.key)});
      nodes.push_back(std::move(c.node));
    }
    // A beam that never left a state out has searched the whole space.
    if (!order.empty()) complete = false;
  }
  return complete;
}

}  // namespace mba::planner
