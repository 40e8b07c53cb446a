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

double TemporalSearch::cheap_bound(const Node& node) const {
  std::vector<ScheduledEnd> pending;
  pending.reserve(node.pending.size());
  for (const auto& p : node.pending) pending.push_back(ScheduledEnd{p.end, p.action});
  const double still = sequential_.estimate(node.state, node.time, pending);
  return objective(node, std::max(node.makespan, node.time + still));
}

bool TemporalSearch::settles_where_seen(const Node& node,
                                        const std::unordered_map<std::string, double>& best_cost) const {
  // A state whose only way on is to let its actions end (nothing can start
  // meanwhile) is as good as the state it comes to rest in. If that one is
  // already kept more cheaply (a Goto back to where the robot just was),
  // the beam has no use for it: without this look-ahead such moves, cheap
  // by every bound, can fill a narrow beam until nothing new is left.
  if (node.pending.empty()) return false;  // at rest already: the duplicate check has seen it
  std::vector<Node> starts;
  Node at = node;
  const auto group = sequential_.one_at_a_time();
  while (!at.pending.empty()) {
    // Where every action is the agent's and it is busy, nothing can start:
    // no need to try them all.
    const bool busy = everything_one_at_a_time_ && std::ranges::any_of(at.pending, [&](const Pending& p) {
                        return group[static_cast<std::size_t>(p.action)] != 0;
                      });
    if (!busy) {
      starts.clear();
      start_successors(at, starts);
      if (!starts.empty()) return false;
    }
    auto next = advance(at);
    if (!next) return false;
    at = std::move(*next);
  }
  const auto it = best_cost.find(key(at, false));
  return it != best_cost.end() && it->second <= objective(at, at.time) + 1e-9;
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
  std::unordered_map<std::string, double> best_cost;
  std::unordered_map<std::string, double> waited_cost;
  const auto improves = [&](double bound) { return bound < out.best_objective - 1e-9; };
  const auto seen = [&](const Node& n) -> auto& { return n.waited ? waited_cost : best_cost; };

  Node root;
  root.state = task_.initial;
  root.cost = objective(root, 0.0);
  if (is_goal(root)) {
    if (improves(root.cost)) record_plan(nodes, root, out);
    return true;
  }
  if (!evaluate(root)) return true;
  std::vector<Kept> layer{{0, key(root, false)}};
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
      if (must_stop(stop, out)) return false;
      if (options_.max_expansions > 0 && out.statistics.expanded >= options_.max_expansions) {
        out.timed_out = true;
        return false;
      }
      // Taken out: expanding adds to `nodes`, and once expanded a kept state
      // is only a step of the plans through it (which keeps memory at
      // width × depth steps, not states).
      Node& stored = nodes[static_cast<std::size_t>(kept.index)];
      Node node = std::move(stored);
      stored.parent = node.parent;
      stored.action = node.action;
      stored.start = node.start;
      stored.duration = node.duration;
      if (const auto it = seen(node).find(kept.key); it != seen(node).end() && it->second < node.cost - 1e-9)
        continue;                           // a cheaper way to the same state was kept since
      if (!improves(node.bound)) continue;  // evaluated when the beam took it; the best plan may be better now
      expand_from(node, kept.index, successors, out);
      for (auto& s : successors) {
        if (is_goal(s)) {
          // Even for a first plan the beam goes on to its end, which its
          // width bounds: the shallowest goal is not the quickest plan.
          if (improves(objective(s, s.makespan))) record_plan(nodes, s, out);
          continue;
        }
        std::string k = key(s, s.waited);
        if (const auto it = seen(s).find(k); it != seen(s).end() && it->second <= s.cost + 1e-9) continue;
        const double rank = cheap_bound(s);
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
      if (settles_where_seen(c.node, best_cost) || !evaluate(c.node) || !improves(c.node.bound)) continue;
      // Only what the beam keeps dominates later states: one it drops must
      // not shut out the same state reached later by another path.
      const auto [it, inserted] = seen(c.node).try_emplace(c.key, c.node.cost);
      if (!inserted) it->second = std::min(it->second, c.node.cost);
      layer.push_back(Kept{static_cast<int>(nodes.size()), std::move(c.key)});
      nodes.push_back(std::move(c.node));
    }
    // A beam that never left a state out has searched the whole space.
    if (!order.empty()) complete = false;
  }
  return complete;
}

}  // namespace mba::planner
