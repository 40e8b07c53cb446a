// The best-first phases of the temporal search: one weighted A* (with Fast
// Downward's alternation between helpful and all successors, and its boost
// on progress), by time or by actions, ended as each phase says.
#include "planner/best_first_phases.hpp"

#include <memory>
#include <queue>

namespace mba::planner {
namespace {

// What a greedy phase that is not the last may use of the time (or the
// expansions) left when it begins.
constexpr double kShareOfAGreedyPhase = 0.5;

struct Entry {
  double f;
  double g;
  int index;
  bool operator>(const Entry& o) const { return f != o.f ? f > o.f : g < o.g; }
};
using Queue = std::priority_queue<Entry, std::vector<Entry>, std::greater<>>;

struct Memory {
  std::vector<TimedNode> nodes;
  SeenCosts seen;
  // Fast Downward's alternation: helpful successors and all successors in
  // two queues, popped in turn.
  Queue preferred;
  Queue all;
};

// A phase's states, handed over to be freed when the phase ends, however it ends.
struct HandOver {
  DeferredRelease* to;
  std::unique_ptr<Memory> memory = std::make_unique<Memory>();
  explicit HandOver(DeferredRelease* release_to) : to(release_to) {}
  HandOver(const HandOver&) = delete;
  HandOver& operator=(const HandOver&) = delete;
  ~HandOver() {
    if (to != nullptr) to->release(std::move(memory));
  }
};

}  // namespace

PhaseEnd best_first_search(SearchContext& search, double weight, bool last_phase, Guidance guidance,
                           std::stop_token stop, SearchOutcome& out) {
  using Node = SearchContext::Node;
  const TimedStates& space = search.space();
  StateEvaluator& evaluator = search.evaluator();
  SearchBudget& budget = search.budget();
  const SearchOptions& options = search.options();
  const HandOver phase{options.spent_states};
  std::vector<Node>& nodes = phase.memory->nodes;
  SeenCosts& seen = phase.memory->seen;
  Queue& preferred = phase.memory->preferred;
  Queue& all = phase.memory->all;
  const auto improves = [&](double bound) { return bound < out.best_objective - 1e-9; };
  const auto record = [&](const Node& goal_node) { search.record_plan(nodes, goal_node, out); };
  // A search by actions looks for any plan, not a quick one: as POPF, it
  // takes states with the same facts and the same actions under way, in
  // the same order, for one, whenever those actions end. Where durations
  // are real numbers, every interleaving of two agents' actions is
  // otherwise a state of its own (IPC 2002 satellite, rovers and
  // driverlog in their time versions), and the search drowns in them. The
  // earliest such state is kept. That makes the phase incomplete: its
  // queue running dry proves nothing.
  const bool timeless = guidance != Guidance::Makespan;

  const std::optional<Node> start = search.root_to_search(nodes, out);
  if (!start) return PhaseEnd::Exhausted;
  const Node& root = *start;
  seen.keep_cheapest(false, space.key(root, false, timeless), root.cost);
  nodes.push_back(root);
  all.push(Entry{0.0, 0.0, 0});
  std::vector<Node> successors;
  std::size_t pops = 0;
  double best_h = kUnreachable;
  int boost = 0;
  while (!preferred.empty() || !all.empty()) {
    if (++pops % 64 == 0 && (budget.must_stop(stop, out) || budget.past_phase_share(out))) return PhaseEnd::Stopped;
    // Progress (a state better than any seen) earns the helpful queue a
    // run of pops of its own, as Fast Downward's preferred-operator boost.
    const bool take_preferred = !preferred.empty() && (boost > 0 || pops % 2 == 0 || all.empty());
    if (boost > 0) --boost;
    Queue& from = take_preferred ? preferred : all;
    const Entry entry = from.top();
    from.pop();
    Node& stored = nodes[static_cast<std::size_t>(entry.index)];
    if (stored.closed) continue;
    stored.closed = true;
    if (seen.beaten(stored.waited, space.key(stored, stored.waited, timeless), stored.cost)) continue;
    if (!evaluator.evaluate(stored) || !improves(stored.bound)) continue;
    const double h = SearchContext::heuristic(stored, guidance);
    if (h < best_h) {
      best_h = h;
      boost = 1000;
    }
    const Node node = stored;
    if (budget.out_of_budget(out) || budget.past_phase_share(out)) return PhaseEnd::Stopped;
    search.expand_from(node, entry.index, successors, out);
    for (auto& s : successors) {
      if (space.is_goal(s)) {
        if (!improves(space.objective(s, s.makespan))) continue;
        record(s);
        if (!options.anytime || !last_phase) return PhaseEnd::Stopped;  // done, or restart with the next weight
        continue;
      }
      std::string k = space.key(s, s.waited, timeless);
      if (!seen.improved_by(s.waited, k, s.cost)) continue;
      seen.of(s.waited)[std::move(k)] = s.cost;
      s.preferred = evaluator.is_helpful(s);
      nodes.push_back(std::move(s));
      const Node& added = nodes.back();
      const double g = guidance == Guidance::Makespan ? added.time : added.steps;
      const double parent_h = SearchContext::heuristic(node, guidance);
      const Entry e{g + weight * parent_h, g, static_cast<int>(nodes.size()) - 1};
      all.push(e);
      if (added.preferred) preferred.push(e);
    }
  }
  return timeless ? PhaseEnd::RanDry : PhaseEnd::Exhausted;
}

bool FirstPlanPhase::run(SearchContext& search, bool /*last*/, std::stop_token stop, SearchOutcome& out) {
  if (out.best) return false;
  return best_first_search(search, weight_, false, Guidance::Makespan, stop, out) == PhaseEnd::Exhausted;
}

PhaseEnd FirstPlanPhase::race(SearchContext& search, std::stop_token stop, SearchOutcome& out) {
  return best_first_search(search, weight_, false, Guidance::Makespan, stop, out);
}

bool ByActionsPhase::run(SearchContext& search, bool last, std::stop_token stop, SearchOutcome& out) {
  // Each plan it finds bounds it anew, until it finds none better.
  const auto done = [&] { return out.cancelled || out.timed_out || (!search.options().anytime && out.best); };
  SearchBudget& budget = search.budget();
  budget.share_what_is_left(last ? 1.0 : kShareOfAGreedyPhase, out);
  bool exhausted = false;
  for (;;) {
    const std::size_t before = out.statistics.plans_found;
    const PhaseEnd end = best_first_search(search, weight_, false, guidance_, stop, out);
    exhausted = end == PhaseEnd::Exhausted;
    if (exhausted || end == PhaseEnd::RanDry || out.statistics.plans_found == before || done() ||
        budget.past_phase_share(out))
      break;
    if (!search.space().one_agent()) search.compress(stop, out);
  }
  budget.share_what_is_left(1.0, out);
  return exhausted;
}

PhaseEnd ByActionsPhase::race(SearchContext& search, std::stop_token stop, SearchOutcome& out) {
  return best_first_search(search, weight_, false, guidance_, stop, out);
}

bool CompletePhase::run(SearchContext& search, bool /*last*/, std::stop_token stop, SearchOutcome& out) {
  return best_first_search(search, weight_, true, Guidance::Makespan, stop, out) == PhaseEnd::Exhausted;
}

}  // namespace mba::planner
