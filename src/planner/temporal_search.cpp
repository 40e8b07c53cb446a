#include "planner/temporal_search.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <queue>

namespace mba::planner {
namespace {

using Clock = std::chrono::steady_clock;

// What a greedy phase that is not the last may use of the time (or the
// expansions) left when it begins.
constexpr double kShareOfAGreedyPhase = 0.5;
// The expansions each phase of the race to a first plan has in its first
// round; they double every round.
constexpr std::size_t kFirstRaceBudget = 1000;

bool finds_first_plans(const SearchPhase& p) {
  return p.kind == SearchPhase::Greedy || p.kind == SearchPhase::Concurrent || p.kind == SearchPhase::FirstPlan ||
         p.kind == SearchPhase::HillClimb;
}

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

}  // namespace

std::vector<SearchPhase> one_agent_phases() {
  return {
      {SearchPhase::Beam, 8},      {SearchPhase::Beam, 16},    {SearchPhase::Beam, 64},
      {SearchPhase::FirstPlan, 5}, {SearchPhase::Beam, 256},   {SearchPhase::Beam, 1024},
      {SearchPhase::Beam, 4096},   {SearchPhase::Beam, 16384}, {SearchPhase::Complete, 1},
  };
}

std::vector<SearchPhase> general_phases() {
  return {
      {SearchPhase::HillClimb, 0}, {SearchPhase::Greedy, 3},  {SearchPhase::Concurrent, 3}, {SearchPhase::FirstPlan, 5},
      {SearchPhase::Beam, 8},      {SearchPhase::Beam, 16},   {SearchPhase::Beam, 64},      {SearchPhase::Beam, 256},
      {SearchPhase::Beam, 1024},   {SearchPhase::Beam, 4096}, {SearchPhase::Beam, 16384},   {SearchPhase::Complete, 1},
  };
}

TemporalSearch::TemporalSearch(const pddl::GroundTask& task, SearchOptions options)
    : task_(task),
      options_(std::move(options)),
      sequential_(task),
      space_(task, sequential_, options_.epsilon, options_.tolerance),
      evaluator_(task, sequential_, space_),
      budget_(options_.deadline, options_.max_expansions) {
  if (options_.phases.empty()) options_.phases = space_.one_agent() ? one_agent_phases() : general_phases();
}

void TemporalSearch::expand_from(const Node& node, int index, std::vector<Node>& successors, SearchOutcome& out) const {
  ++out.statistics.expanded;
  successors.clear();
  space_.expand(node, successors);
  for (auto& s : successors) {
    ++out.statistics.generated;
    s.parent = index;
    s.steps = node.steps + (s.action >= 0 ? 1 : 0);
    s.cost = space_.objective(s, s.time);
    s.waited = s.action < 0 && s.pending.empty() && node.pending.empty();
  }
}

double TemporalSearch::heuristic(const Node& node, Guidance guidance) {
  switch (guidance) {
    case Guidance::Makespan: return node.h;
    case Guidance::ActionsWithPending: return node.h_actions + static_cast<double>(node.pending.size());
    case Guidance::ActionsToStart: return node.h_actions;
  }
  return node.h;
}

std::optional<TemporalSearch::Node> TemporalSearch::root_to_search(std::vector<Node>& nodes, SearchOutcome& out) const {
  Node start = space_.initial_node();
  if (!space_.is_goal(start)) return start;
  if (start.cost < out.best_objective - 1e-9) record_plan(nodes, start, out);
  return std::nullopt;
}

void TemporalSearch::record_plan(std::vector<Node>& nodes, const Node& goal, SearchOutcome& out) const {
  nodes.push_back(goal);
  publish(space_.extract(nodes, static_cast<int>(nodes.size()) - 1), space_.objective(goal, goal.makespan), out);
}

void TemporalSearch::publish(pddl::Plan plan, double objective, SearchOutcome& out) const {
  out.best = std::move(plan);
  out.best_objective = objective;
  ++out.statistics.plans_found;
  out.statistics.best_plan_seconds = seconds_since(began_);
  if (!out.statistics.first_plan_seconds) out.statistics.first_plan_seconds = out.statistics.best_plan_seconds;
  if (options_.on_plan) options_.on_plan(*out.best, out.best_objective);
}

TemporalSearch::PhaseEnd TemporalSearch::run_phase(double weight, bool last_phase, Guidance guidance,
                                                   std::stop_token stop, SearchOutcome& out) {
  struct Entry {
    double f;
    double g;
    int index;
    bool operator>(const Entry& o) const { return f != o.f ? f > o.f : g < o.g; }
  };
  using Queue = std::priority_queue<Entry, std::vector<Entry>, std::greater<>>;
  struct Memory {
    std::vector<Node> nodes;
    SeenCosts seen;
    // Fast Downward's alternation: helpful successors and all successors in
    // two queues, popped in turn.
    Queue preferred;
    Queue all;
  };
  // Handed over when the phase ends, however it ends.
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
  const HandOver phase{options_.spent_states};
  std::vector<Node>& nodes = phase.memory->nodes;
  SeenCosts& seen = phase.memory->seen;
  Queue& preferred = phase.memory->preferred;
  Queue& all = phase.memory->all;
  const auto improves = [&](double bound) { return bound < out.best_objective - 1e-9; };
  const auto record = [&](const Node& goal_node) { record_plan(nodes, goal_node, out); };
  // A search by actions looks for any plan, not a quick one: as POPF, it
  // takes states with the same facts and the same actions under way, in
  // the same order, for one, whenever those actions end. Where durations
  // are real numbers, every interleaving of two agents' actions is
  // otherwise a state of its own (IPC 2002 satellite, rovers and
  // driverlog in their time versions), and the search drowns in them. The
  // earliest such state is kept. That makes the phase incomplete: its
  // queue running dry proves nothing.
  const bool timeless = guidance != Guidance::Makespan;

  const std::optional<Node> start = root_to_search(nodes, out);
  if (!start) return PhaseEnd::Exhausted;
  const Node& root = *start;
  seen.keep_cheapest(false, space_.key(root, false, timeless), root.cost);
  nodes.push_back(root);
  all.push(Entry{0.0, 0.0, 0});
  std::vector<Node> successors;
  std::size_t pops = 0;
  double best_h = kUnreachable;
  int boost = 0;
  while (!preferred.empty() || !all.empty()) {
    if (++pops % 64 == 0 && (budget_.must_stop(stop, out) || budget_.past_phase_share(out))) return PhaseEnd::Stopped;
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
    if (seen.beaten(stored.waited, space_.key(stored, stored.waited, timeless), stored.cost)) continue;
    if (!evaluator_.evaluate(stored) || !improves(stored.bound)) continue;
    const double h = heuristic(stored, guidance);
    if (h < best_h) {
      best_h = h;
      boost = 1000;
    }
    const Node node = stored;
    if (budget_.out_of_budget(out) || budget_.past_phase_share(out)) return PhaseEnd::Stopped;
    expand_from(node, entry.index, successors, out);
    for (auto& s : successors) {
      if (space_.is_goal(s)) {
        if (!improves(space_.objective(s, s.makespan))) continue;
        record(s);
        if (!options_.anytime || !last_phase) return PhaseEnd::Stopped;  // done, or restart with the next weight
        continue;
      }
      std::string k = space_.key(s, s.waited, timeless);
      if (!seen.improved_by(s.waited, k, s.cost)) continue;
      seen.of(s.waited)[std::move(k)] = s.cost;
      s.preferred = evaluator_.is_helpful(s);
      nodes.push_back(std::move(s));
      const Node& added = nodes.back();
      const double g = guidance == Guidance::Makespan ? added.time : added.steps;
      const double parent_h = heuristic(node, guidance);
      const Entry e{g + weight * parent_h, g, static_cast<int>(nodes.size()) - 1};
      all.push(e);
      if (added.preferred) preferred.push(e);
    }
  }
  return timeless ? PhaseEnd::RanDry : PhaseEnd::Exhausted;
}

std::size_t TemporalSearch::width_that_fits(std::size_t wanted, const BeamCost& last, const SearchOutcome& out) const {
  // A beam's work grows with its width, and one cut off by the deadline (or
  // the expansion budget) gives nothing: the widest that should still fit,
  // by the rate of the last one, runs instead; none when that is no wider.
  if (last.width == 0 || last.expanded == 0) return wanted;
  constexpr double kMargin = 0.85;
  double fits = static_cast<double>(wanted);
  // With a budget of expansions (deterministic runs), the clock plays no part.
  if (options_.max_expansions > 0) {
    const double left = static_cast<double>(options_.max_expansions) - static_cast<double>(out.statistics.expanded);
    fits = std::min(fits, kMargin * left / static_cast<double>(last.expanded) * static_cast<double>(last.width));
  } else if (options_.deadline != Clock::time_point::max() && last.seconds > 0.0) {
    const double left = std::chrono::duration<double>(options_.deadline - Clock::now()).count();
    fits = std::min(fits, kMargin * left / last.seconds * static_cast<double>(last.width));
  }
  const auto width = static_cast<std::size_t>(std::max(0.0, fits));
  return width > last.width ? width : 0;
}

TemporalSearch::Guidance TemporalSearch::guidance_of(const SearchPhase& p) {
  return p.kind == SearchPhase::Greedy       ? Guidance::ActionsWithPending
         : p.kind == SearchPhase::Concurrent ? Guidance::ActionsToStart
                                             : Guidance::Makespan;
}

// Until a first plan, the schedule's leading hill-climbing, greedy,
// concurrent and first-plan phases take turns, each with an expansion budget that doubles
// every round: one stuck on a plateau (greedy by actions on satellite with
// time windows) keeps the time from another that finds a plan at once (by
// makespan, there) for no longer than that one needs. Where one agent does
// everything, the schedule runs as written: its beams come first.
void TemporalSearch::race_to_a_first_plan(std::stop_token stop, SearchOutcome& out) {
  std::vector<SearchPhase> lead;
  for (const auto& p : options_.phases) {
    if (!finds_first_plans(p)) break;
    lead.push_back(p);
  }
  if (lead.size() < 2 || space_.one_agent()) return;
  // A phase that ran dry would again with more: the race goes on while
  // one of them was cut short.
  std::vector<char> dry(lead.size(), 0);
  // A phase cut off by its share returns without a word on the clock: ask it.
  for (std::size_t budget = kFirstRaceBudget;
       !out.best && !out.exhausted && !budget_.must_stop(stop, out) && !budget_.out_of_budget(out); budget *= 2) {
    bool cut_short = false;
    for (std::size_t i = 0; i < lead.size() && !out.best && !out.exhausted; ++i) {
      if (dry[i] != 0) continue;
      budget_.give_phase(budget, out);
      const PhaseEnd end = lead[i].kind == SearchPhase::HillClimb
                               ? run_hill_climb(stop, out)
                               : run_phase(lead[i].parameter, false, guidance_of(lead[i]), stop, out);
      out.exhausted = end == PhaseEnd::Exhausted;
      if (end == PhaseEnd::RanDry) dry[i] = 1;
      if (lead[i].kind == SearchPhase::HillClimb) climb_stuck_ = dry[i] != 0;
      cut_short = cut_short || end == PhaseEnd::Stopped;
      if (out.cancelled || out.timed_out) break;
    }
    if (!cut_short) break;
  }
  budget_.share_what_is_left(1.0, out);
}

SearchOutcome TemporalSearch::run(std::stop_token stop) {
  began_ = Clock::now();
  SearchOutcome out;
  const auto done = [&] { return out.cancelled || out.timed_out || (!options_.anytime && out.best); };
  race_to_a_first_plan(stop, out);
  if (out.best && !space_.one_agent() && !out.cancelled) compress(stop, out);
  BeamCost last;
  for (const SearchPhase& phase : options_.phases) {
    if (done() || out.exhausted) break;
    const std::size_t plans_before = out.statistics.plans_found;
    switch (phase.kind) {
      case SearchPhase::Beam: {
        const std::size_t width = width_that_fits(static_cast<std::size_t>(phase.parameter), last, out);
        if (width == 0) break;
        const auto began = Clock::now();
        const std::size_t expanded = out.statistics.expanded;
        out.exhausted = run_beam(width, stop, out);
        last = BeamCost{width, seconds_since(began), out.statistics.expanded - expanded};
        break;
      }
      case SearchPhase::FirstPlan:
        if (!out.best)
          out.exhausted = run_phase(phase.parameter, false, Guidance::Makespan, stop, out) == PhaseEnd::Exhausted;
        break;
      case SearchPhase::HillClimb:
        if (!out.best && !climb_stuck_) climb_stuck_ = run_hill_climb(stop, out) == PhaseEnd::RanDry;
        break;
      case SearchPhase::Greedy:
      case SearchPhase::Concurrent: {
        // Each plan it finds bounds it anew, until it finds none better.
        // Unless it is the last phase, it has half of what is left (time or
        // expansions): where it cannot find a plan, the next one may.
        const Guidance guidance = guidance_of(phase);
        budget_.share_what_is_left(&phase == &options_.phases.back() ? 1.0 : kShareOfAGreedyPhase, out);
        for (;;) {
          const std::size_t before = out.statistics.plans_found;
          const PhaseEnd end = run_phase(phase.parameter, false, guidance, stop, out);
          out.exhausted = end == PhaseEnd::Exhausted;
          if (out.exhausted || end == PhaseEnd::RanDry || out.statistics.plans_found == before || done() ||
              budget_.past_phase_share(out))
            break;
          if (!space_.one_agent()) compress(stop, out);
        }
        budget_.share_what_is_left(1.0, out);
        break;
      }
      case SearchPhase::Complete:
        out.exhausted = run_phase(phase.parameter, true, Guidance::Makespan, stop, out) == PhaseEnd::Exhausted;
        break;
    }
    // A new plan is worth polishing before the next phase: a better one
    // bounds that phase more tightly. Where several agents act, its steps
    // move as early as they can first, even for a first plan only: that is
    // cheap beside the search, and makes the plan's steps overlap.
    const bool found = out.statistics.plans_found > plans_before && !out.cancelled;
    if (found && !space_.one_agent()) compress(stop, out);
    if (options_.anytime && options_.polish && !out.exhausted && found) polish(stop, out);
  }
  out.proven_optimal =
      out.exhausted && out.best.has_value() && space_.metric_monotone() && !task_.durations_at_bounds_only;
  out.statistics.total_seconds = seconds_since(began_);
  return out;
}

}  // namespace mba::planner
