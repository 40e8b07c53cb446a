#include "planner/temporal_search.hpp"

#include "planner/window_tour.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <queue>
#include <unordered_map>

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

// True when the expression can only grow as time passes and accumulators
// grow: sums and non-negative multiples of total-time and such fluents.
bool is_monotone(const pddl::GroundExpression& e, const std::vector<char>& accumulator) {
  switch (e.kind) {
    case pddl::ExprKind::Number: return true;
    case pddl::ExprKind::TotalTime: return true;
    case pddl::ExprKind::Fluent: return accumulator[static_cast<std::size_t>(e.fluent)] != 0;
    case pddl::ExprKind::Add: return is_monotone(e.operands[0], accumulator) && is_monotone(e.operands[1], accumulator);
    case pddl::ExprKind::Mul:
      return (e.operands[0].is_constant() && e.operands[0].value >= 0 && is_monotone(e.operands[1], accumulator)) ||
             (e.operands[1].is_constant() && e.operands[1].value >= 0 && is_monotone(e.operands[0], accumulator));
    default: return false;
  }
}

// The atoms that can be true (initially, or made so) and can be false
// (initially, or made so): only they tell states apart.
std::vector<int> atoms_that_change(const pddl::GroundTask& task) {
  std::vector<char> can_be_true(task.atom_names.size(), 0);
  std::vector<char> can_be_false(task.atom_names.size(), 0);
  for (std::size_t i = 0; i < can_be_true.size(); ++i) (task.initial.atoms[i] ? can_be_true : can_be_false)[i] = 1;
  for (const auto& a : task.actions)
    for (const auto* effects : {&a.start_effects, &a.end_effects}) {
      effects->for_each_add([&](int x) { can_be_true[static_cast<std::size_t>(x)] = 1; });
      effects->for_each_delete([&](int x) { can_be_false[static_cast<std::size_t>(x)] = 1; });
    }
  for (const auto& t : task.timed_literals)
    (t.positive ? can_be_true : can_be_false)[static_cast<std::size_t>(t.atom)] = 1;
  std::vector<int> atoms;
  for (std::size_t i = 0; i < can_be_true.size(); ++i)
    if (can_be_true[i] != 0 && can_be_false[i] != 0) atoms.push_back(static_cast<int>(i));
  return atoms;
}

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
    : task_(task), options_(std::move(options)), relaxation_(task), sequential_(task) {
  for (const auto& a : task.actions) {
    start_footprints_.push_back(pddl::start_footprint(task, a));
    end_footprints_.push_back(pddl::end_footprint(task, a));
  }
  for (const auto& t : task.timed_literals) til_footprints_.push_back(pddl::timed_literal_footprint(t));
  index_by_trigger();
  const std::vector<char> clock = task.clock_atoms();
  for (const int atom : atoms_that_change(task)) {
    key_atoms_.push_back(atom);
    if (clock[static_cast<std::size_t>(atom)] == 0) key_atoms_at_rest_.push_back(atom);
  }
  const auto group = sequential_.one_at_a_time();
  everything_one_at_a_time_ = !group.empty() && std::ranges::all_of(group, [](char in) { return in != 0; });
  if (options_.phases.empty()) options_.phases = everything_one_at_a_time_ ? one_agent_phases() : general_phases();
  // One agent's windows are window_work_ahead's, travel included.
  if (!everything_one_at_a_time_)
    if (ResourceDeadlines check(task); check.active()) resource_deadlines_.emplace(std::move(check));

  // A fluent that no condition, duration or other fluent's effect reads only
  // accumulates (like the distance travelled): it belongs to the objective,
  // not to the state's identity.
  std::vector<int> read;
  for (const auto& a : task.actions) {
    for (const auto* c : {&a.at_start, &a.over_all, &a.at_end}) c->collect_fluents(read);
    a.duration.collect_fluents(read);
    for (const auto* effects : {&a.start_effects, &a.end_effects}) {
      effects->for_each_numeric([&](const pddl::NumericEffect& n) { n.value.collect_fluents(read); });
      for (const auto& c : effects->conditional) c.condition.collect_fluents(read);
    }
  }
  task.goal.collect_fluents(read);
  fluent_in_key_.assign(task.fluent_names.size(), 0);
  for (const int f : read) fluent_in_key_[static_cast<std::size_t>(f)] = 1;
  std::vector<char> accumulator(task.fluent_names.size(), 1);
  for (std::size_t f = 0; f < accumulator.size(); ++f) accumulator[f] = fluent_in_key_[f] == 0 ? 1 : 0;
  for (const auto& a : task.actions)
    for (const auto* effects : {&a.start_effects, &a.end_effects})
      effects->for_each_numeric([&](const pddl::NumericEffect& n) {
        const bool grows = n.kind == pddl::EffectKind::Increase && n.value.is_constant() && n.value.value >= 0;
        if (!grows) accumulator[static_cast<std::size_t>(n.fluent)] = 0;
      });
  metric_monotone_ = !task.metric || (task.metric->minimize && is_monotone(task.metric->expression, accumulator));
  // Skipping a detour ends no later and adds no more to the accumulators:
  // with a metric that only grows with those, it can never cost a best plan.
  // Where conditions have alternatives or effects have conditions, what a
  // move makes possible is more than the places it reaches: no pruning then.
  const auto has_alternatives = [](const pddl::GroundAction& a) {
    return !a.at_start.any_of.empty() || !a.over_all.any_of.empty() || !a.at_end.any_of.empty() ||
           a.has_conditional_effects();
  };
  const bool disjunctive =
      !task.goal.any_of.empty() || std::ranges::any_of(task.actions, has_alternatives) || !task.derived_rules.empty();
  if (everything_one_at_a_time_ && metric_monotone_ && sequential_.locations() && !disjunctive)
    if (auto relevance = MoveRelevance::find(task, *sequential_.locations(), sequential_.group_atom(), fluent_in_key_))
      move_relevance_.emplace(std::move(*relevance));
}

void TemporalSearch::index_by_trigger() {
  // Each action is filed under the fact of its start condition that the
  // fewest actions need (a robot's Goto under where it leaves from, not
  // under `idle`), so that a state looks at the few actions that may apply.
  std::vector<int> needers(task_.atom_names.size(), 0);
  for (const auto& a : task_.actions)
    for (const auto& l : a.at_start.literals)
      if (l.positive) ++needers[static_cast<std::size_t>(l.atom)];
  std::vector<int> slot(task_.atom_names.size(), -1);
  for (std::size_t a = 0; a < task_.actions.size(); ++a) {
    int trigger = -1;
    for (const auto& l : task_.actions[a].at_start.literals)
      if (l.positive &&
          (trigger < 0 || needers[static_cast<std::size_t>(l.atom)] < needers[static_cast<std::size_t>(trigger)]))
        trigger = l.atom;
    if (trigger < 0) {
      untriggered_.push_back(static_cast<int>(a));
      continue;
    }
    auto& s = slot[static_cast<std::size_t>(trigger)];
    if (s < 0) {
      s = static_cast<int>(trigger_atoms_.size());
      trigger_atoms_.push_back(trigger);
      triggered_.emplace_back();
    }
    triggered_[static_cast<std::size_t>(s)].push_back(static_cast<int>(a));
  }
}

const pddl::Footprint& TemporalSearch::footprint(int happening) const {
  if (happening < 0) return til_footprints_[static_cast<std::size_t>(-happening - 1)];
  const auto a = static_cast<std::size_t>(happening / 2);
  return happening % 2 == 0 ? start_footprints_[a] : end_footprints_[a];
}

double TemporalSearch::objective(const Node& node, double total_time) const {
  if (!task_.metric) return total_time;
  const double v = task_.metric->expression.evaluate(node.state.values, pddl::kUndefined, total_time);
  return task_.metric->minimize ? v : -v;
}

std::string TemporalSearch::key(const Node& node, bool with_clock, bool timeless) const {
  std::string k;
  k.reserve(key_atoms_.size() / 8 + 16 + 16 * node.pending.size());
  // With nothing pending, a state differs from the same state later only by
  // the clock, which waiting catches up: the earlier one dominates, so the
  // facts the clock decides (and how many timed literals have passed) stay
  // out of its identity and the cost comparison keeps the earliest. Its own
  // waiting (a timed literal passing) is the exception: that state is the
  // same with a later clock, and is told apart by the clock (`with_clock`).
  const bool at_rest = node.pending.empty() && !with_clock;
  const auto& atoms = at_rest ? key_atoms_at_rest_ : key_atoms_;
  unsigned char byte = 0;
  for (std::size_t i = 0; i < atoms.size(); ++i) {
    if (node.state.atoms[static_cast<std::size_t>(atoms[i])]) byte = static_cast<unsigned char>(byte | (1U << (i % 8)));
    if (i % 8 == 7) {
      k.push_back(static_cast<char>(byte));
      byte = 0;
    }
  }
  k.push_back(static_cast<char>(byte));
  const auto append = [&k](const auto& value) {
    char bytes[sizeof(value)];
    std::memcpy(bytes, &value, sizeof(value));
    k.append(bytes, sizeof(value));
  };
  for (std::size_t f = 0; f < node.state.values.size(); ++f)
    if (fluent_in_key_[f] != 0) append(node.state.values[f]);
  if (!at_rest) append(node.next_til);
  for (const auto& p : node.pending) {
    append(p.action);
    if (!timeless) append(static_cast<std::int64_t>(std::llround((p.end - node.time) * 1e6)));
  }
  return k;
}

bool TemporalSearch::conflicts_with_last(const Node& node, double time, int happening) const {
  return std::ranges::any_of(node.last, [&](const Happened& other) {
    return time - other.time <= options_.tolerance && pddl::interfere(footprint(other.happening), footprint(happening));
  });
}

std::vector<TemporalSearch::Happened> TemporalSearch::recent(const Node& node, double time, int happening) const {
  std::vector<Happened> out;
  for (const auto& h : node.last)
    if (time - h.time <= options_.tolerance) out.push_back(h);
  out.push_back(Happened{happening, time});
  return out;
}

bool TemporalSearch::conflicts_with_pending(const Node& node, double time, int happening) const {
  for (const auto& p : node.pending) {
    if (std::abs(p.end - time) <= options_.tolerance &&
        pddl::interfere(footprint(2 * p.action + 1), footprint(happening)))
      return true;
  }
  for (std::size_t k = node.next_til; k < task_.timed_literals.size(); ++k) {
    const double t = task_.timed_literals[k].time;
    if (t > time + options_.tolerance) break;
    if (std::abs(t - time) <= options_.tolerance &&
        pddl::interfere(footprint(-static_cast<int>(k) - 1), footprint(happening)))
      return true;
  }
  return false;
}

bool TemporalSearch::invariants_hold(const Node& node) const {
  return std::ranges::all_of(node.pending, [&](const Pending& p) {
    return task_.actions[static_cast<std::size_t>(p.action)].over_all.holds(node.state, p.duration);
  });
}

bool TemporalSearch::is_goal(const Node& node) const {
  if (!node.pending.empty() || !task_.goal.holds(node.state)) return false;
  // The validator applies no timed literal after the plan's end: a goal
  // reached by waiting for one without acting after it is not a goal there.
  return node.next_til == 0 || task_.timed_literals[node.next_til - 1].time <= node.makespan;
}

double TemporalSearch::next_event(const Node& node) const {
  double next = kUnreachable;
  if (!node.pending.empty()) next = node.pending.front().end;
  if (node.next_til < task_.timed_literals.size()) next = std::min(next, task_.timed_literals[node.next_til].time);
  return next;
}

std::optional<TemporalSearch::Node> TemporalSearch::start(const Node& node, std::size_t a, double next_event) const {
  const auto& action = task_.actions[a];
  if (!action.at_start.holds(node.state)) return std::nullopt;
  const double d = action.durative ? action.duration.evaluate(node.state.values) : 0.0;
  if (std::isnan(d) || (action.durative && d < 0.0)) return std::nullopt;
  if (action.duration_bounds && !(action.duration_bounds->first.evaluate(node.state.values) <=
                                  action.duration_bounds->second.evaluate(node.state.values)))
    return std::nullopt;  // no duration fits between the bounds here
  // Its start and end within the tolerance interfere with each other: no
  // valid plan has it (see pddl::validate).
  if (action.durative && d < options_.tolerance && pddl::interfere(start_footprints_[a], end_footprints_[a]))
    return std::nullopt;
  const int start = static_cast<int>(2 * a);
  const double s = node.time + (conflicts_with_last(node, node.time, start) ? options_.epsilon : 0.0);
  if (s > next_event) return std::nullopt;  // that event must happen first: advance to it
  if (conflicts_with_pending(node, s, start)) return std::nullopt;
  if (action.durative && conflicts_with_pending(node, s + d, start + 1)) return std::nullopt;
  Node next;
  next.state = node.state;
  if (!action.start_effects.apply(next.state, d)) return std::nullopt;
  task_.update_derived(next.state);
  if (action.durative && !action.over_all.holds(next.state, d)) return std::nullopt;
  next.pending = node.pending;
  if (!invariants_hold(next)) return std::nullopt;
  next.time = s;
  next.last = recent(node, s, start);
  next.next_til = node.next_til;
  next.makespan = std::max(node.makespan, s + d);
  next.action = static_cast<int>(a);
  next.start = s;
  next.duration = d;
  if (action.durative) {
    const Pending p{s + d, static_cast<int>(a), d};
    next.pending.insert(std::ranges::upper_bound(next.pending, p.end, {}, &Pending::end), p);
  }
  return next;
}

void TemporalSearch::start_successors(const Node& node, std::vector<Node>& successors) const {
  const double next = next_event(node);
  // Only actions whose trigger fact holds can apply; in the order of the
  // task, so that the search does not depend on the index.
  std::vector<int> tried = untriggered_;
  for (std::size_t t = 0; t < trigger_atoms_.size(); ++t)
    if (node.state.atoms[static_cast<std::size_t>(trigger_atoms_[t])])
      tried.insert(tried.end(), triggered_[t].begin(), triggered_[t].end());
  std::ranges::sort(tried);
  std::vector<char> usable;  // found at the first move that applies
  for (const int index : tried) {
    const auto a = static_cast<std::size_t>(index);
    if (move_relevance_ && sequential_.locations()->is_move(index)) {
      if (!task_.actions[a].at_start.holds(node.state)) continue;
      if (usable.empty()) move_relevance_->usable_actions(node.state, node.next_til, scheduled_ends(node), usable);
      if (usable[a] == 0) continue;
    }
    if (auto successor = start(node, a, next)) successors.push_back(std::move(*successor));
  }
}

std::optional<TemporalSearch::Node> TemporalSearch::advance(const Node& node) const {
  const bool has_til = node.next_til < task_.timed_literals.size();
  if (node.pending.empty() && !has_til) return std::nullopt;
  Node next;
  next.state = node.state;
  next.pending = node.pending;
  next.next_til = node.next_til;
  next.makespan = node.makespan;
  int happening = 0;
  // At one instant, action ends come before timed literals, as in the validator.
  if (!node.pending.empty() && (!has_til || node.pending.front().end <= task_.timed_literals[node.next_til].time)) {
    const Pending p = node.pending.front();
    next.pending.erase(next.pending.begin());
    const auto& action = task_.actions[static_cast<std::size_t>(p.action)];
    if (!action.at_end.holds(node.state, p.duration)) return std::nullopt;
    if (!action.end_effects.apply(next.state, p.duration)) return std::nullopt;
    task_.update_derived(next.state);
    next.time = p.end;
    happening = 2 * p.action + 1;
  } else {
    const auto& til = task_.timed_literals[node.next_til];
    next.state.atoms[static_cast<std::size_t>(til.atom)] = til.positive;
    task_.update_derived(next.state);
    ++next.next_til;
    next.time = std::max(node.time, til.time);
    happening = -static_cast<int>(node.next_til) - 1;
  }
  if (next.time != node.time && conflicts_with_last(node, next.time, happening)) return std::nullopt;
  next.last = recent(node, next.time, happening);
  if (!invariants_hold(next)) return std::nullopt;
  return next;
}

std::optional<TemporalSearch::Node> TemporalSearch::settle(Node started) const {
  const int action = started.action;
  const double start = started.start;
  const double duration = started.duration;
  while (!started.pending.empty()) {
    auto next = advance(started);
    if (!next) return std::nullopt;
    started = std::move(*next);
  }
  // Still the node that started the action: its step is what plans show.
  started.action = action;
  started.start = start;
  started.duration = duration;
  return started;
}

void TemporalSearch::expand(const Node& node, std::vector<Node>& successors) const {
  start_successors(node, successors);
  if (everything_one_at_a_time_) {
    // Every action is the agent's and it does one at a time: once one has
    // started, nothing can happen but timed literals and its end. Going
    // straight there halves the states, and makes a successor that only
    // comes back to a state already seen a duplicate at once.
    std::size_t kept = 0;
    for (auto& s : successors)
      if (auto at = settle(std::move(s))) successors[kept++] = std::move(*at);
    successors.resize(kept);
  }
  if (auto next = advance(node)) successors.push_back(std::move(*next));
}

void TemporalSearch::expand_from(const Node& node, int index, std::vector<Node>& successors, SearchOutcome& out) const {
  ++out.statistics.expanded;
  successors.clear();
  expand(node, successors);
  for (auto& s : successors) {
    ++out.statistics.generated;
    s.parent = index;
    s.steps = node.steps + (s.action >= 0 ? 1 : 0);
    s.cost = objective(s, s.time);
    s.waited = s.action < 0 && s.pending.empty() && node.pending.empty();
  }
}

double TemporalSearch::window_work_ahead(const Node& node, std::span<const ScheduledEnd> pending,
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

std::vector<ScheduledEnd> TemporalSearch::scheduled_ends(const Node& node) const {
  std::vector<ScheduledEnd> ends;
  ends.reserve(node.pending.size());
  for (const auto& p : node.pending) ends.push_back(ScheduledEnd{p.end, p.action});
  return ends;
}

bool TemporalSearch::evaluate(Node& node) {
  const std::vector<ScheduledEnd> pending = scheduled_ends(node);
  if (move_relevance_) move_relevance_->usable_actions(node.state, node.next_til, pending, usable_);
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
  node.bound = metric_monotone_ ? objective(node, makespan_bound) : -kUnreachable;
  node.cost = objective(node, node.time);
  return true;
}

double TemporalSearch::heuristic(const Node& node, Guidance guidance) {
  switch (guidance) {
    case Guidance::Makespan: return node.h;
    case Guidance::ActionsWithPending: return node.h_actions + static_cast<double>(node.pending.size());
    case Guidance::ActionsToStart: return node.h_actions;
  }
  return node.h;
}

TemporalSearch::Node TemporalSearch::initial_node() const {
  Node root;
  root.state = task_.initial;
  root.cost = objective(root, 0.0);
  return root;
}

std::optional<TemporalSearch::Node> TemporalSearch::root_to_search(std::vector<Node>& nodes, SearchOutcome& out) const {
  Node start = initial_node();
  if (!is_goal(start)) return start;
  if (start.cost < out.best_objective - 1e-9) record_plan(nodes, start, out);
  return std::nullopt;
}

void TemporalSearch::record_plan(std::vector<Node>& nodes, const Node& goal, SearchOutcome& out) const {
  nodes.push_back(goal);
  publish(extract(nodes, static_cast<int>(nodes.size()) - 1), objective(goal, goal.makespan), out);
}

void TemporalSearch::publish(pddl::Plan plan, double objective, SearchOutcome& out) const {
  out.best = std::move(plan);
  out.best_objective = objective;
  ++out.statistics.plans_found;
  out.statistics.best_plan_seconds = seconds_since(began_);
  if (!out.statistics.first_plan_seconds) out.statistics.first_plan_seconds = out.statistics.best_plan_seconds;
  if (options_.on_plan) options_.on_plan(*out.best, out.best_objective);
}

bool TemporalSearch::out_of_budget(SearchOutcome& out) const {
  const bool spent = options_.max_expansions > 0 && out.statistics.expanded >= options_.max_expansions;
  if (spent) out.timed_out = true;
  return spent;
}

void TemporalSearch::share_what_is_left(double fraction, const SearchOutcome& out) {
  const auto now = Clock::now();
  phase_deadline_ = options_.deadline == Clock::time_point::max()
                        ? Clock::time_point::max()
                        : now + std::chrono::duration_cast<Clock::duration>((options_.deadline - now) * fraction);
  phase_expansions_ = options_.max_expansions == 0
                          ? 0
                          : out.statistics.expanded +
                                static_cast<std::size_t>(
                                    fraction * static_cast<double>(options_.max_expansions - out.statistics.expanded));
}

bool TemporalSearch::past_phase_share(const SearchOutcome& out) const {
  return (phase_expansions_ > 0 && out.statistics.expanded >= phase_expansions_) || Clock::now() >= phase_deadline_;
}

bool TemporalSearch::must_stop(std::stop_token stop, SearchOutcome& out) const {
  if (stop.stop_requested())
    out.cancelled = true;
  else if (Clock::now() >= options_.deadline)
    out.timed_out = true;
  return out.cancelled || out.timed_out;
}

pddl::PlanStep TemporalSearch::step_of(const Node& started) const {
  const auto& a = task_.actions[static_cast<std::size_t>(started.action)];
  pddl::PlanStep step{started.start, a.name, a.args, std::nullopt};
  if (a.durative) step.duration = started.duration;
  return step;
}

pddl::Plan TemporalSearch::extract(const std::vector<Node>& nodes, int index) const {
  pddl::Plan plan;
  for (int i = index; i >= 0; i = nodes[static_cast<std::size_t>(i)].parent)
    if (nodes[static_cast<std::size_t>(i)].action >= 0)
      plan.steps.push_back(step_of(nodes[static_cast<std::size_t>(i)]));
  std::ranges::reverse(plan.steps);
  return plan;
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
  seen.keep_cheapest(false, key(root, false, timeless), root.cost);
  nodes.push_back(root);
  all.push(Entry{0.0, 0.0, 0});
  std::vector<Node> successors;
  std::size_t pops = 0;
  double best_h = kUnreachable;
  int boost = 0;
  while (!preferred.empty() || !all.empty()) {
    if (++pops % 64 == 0 && (must_stop(stop, out) || past_phase_share(out))) return PhaseEnd::Stopped;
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
    if (seen.beaten(stored.waited, key(stored, stored.waited, timeless), stored.cost)) continue;
    if (!evaluate(stored) || !improves(stored.bound)) continue;
    const double h = heuristic(stored, guidance);
    if (h < best_h) {
      best_h = h;
      boost = 1000;
    }
    const Node node = stored;
    if (out_of_budget(out) || past_phase_share(out)) return PhaseEnd::Stopped;
    expand_from(node, entry.index, successors, out);
    for (auto& s : successors) {
      if (is_goal(s)) {
        if (!improves(objective(s, s.makespan))) continue;
        record(s);
        if (!options_.anytime || !last_phase) return PhaseEnd::Stopped;  // done, or restart with the next weight
        continue;
      }
      std::string k = key(s, s.waited, timeless);
      if (!seen.improved_by(s.waited, k, s.cost)) continue;
      seen.of(s.waited)[std::move(k)] = s.cost;
      s.preferred = is_helpful(s);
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
  if (lead.size() < 2 || everything_one_at_a_time_) return;
  // A phase that ran dry would again with more: the race goes on while
  // one of them was cut short.
  std::vector<char> dry(lead.size(), 0);
  // A phase cut off by its share returns without a word on the clock: ask it.
  for (std::size_t budget = kFirstRaceBudget;
       !out.best && !out.exhausted && !must_stop(stop, out) && !out_of_budget(out); budget *= 2) {
    bool cut_short = false;
    for (std::size_t i = 0; i < lead.size() && !out.best && !out.exhausted; ++i) {
      if (dry[i] != 0) continue;
      phase_deadline_ = options_.deadline;
      phase_expansions_ = out.statistics.expanded + budget;
      if (options_.max_expansions > 0) phase_expansions_ = std::min(phase_expansions_, options_.max_expansions);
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
  share_what_is_left(1.0, out);
}

SearchOutcome TemporalSearch::run(std::stop_token stop) {
  began_ = Clock::now();
  SearchOutcome out;
  const auto done = [&] { return out.cancelled || out.timed_out || (!options_.anytime && out.best); };
  race_to_a_first_plan(stop, out);
  if (out.best && !everything_one_at_a_time_ && !out.cancelled) compress(stop, out);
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
        share_what_is_left(&phase == &options_.phases.back() ? 1.0 : kShareOfAGreedyPhase, out);
        for (;;) {
          const std::size_t before = out.statistics.plans_found;
          const PhaseEnd end = run_phase(phase.parameter, false, guidance, stop, out);
          out.exhausted = end == PhaseEnd::Exhausted;
          if (out.exhausted || end == PhaseEnd::RanDry || out.statistics.plans_found == before || done() ||
              past_phase_share(out))
            break;
          if (!everything_one_at_a_time_) compress(stop, out);
        }
        share_what_is_left(1.0, out);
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
    if (found && !everything_one_at_a_time_) compress(stop, out);
    if (options_.anytime && options_.polish && !out.exhausted && found) polish(stop, out);
  }
  out.proven_optimal = out.exhausted && out.best.has_value() && metric_monotone_ && !task_.durations_at_bounds_only;
  out.statistics.total_seconds = seconds_since(began_);
  return out;
}

}  // namespace mba::planner
