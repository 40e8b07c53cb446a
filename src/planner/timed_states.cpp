#include "planner/timed_states.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace mba::planner {
namespace {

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

TimedStates::TimedStates(const pddl::GroundTask& task, const SequentialBound& sequential, double epsilon,
                         double tolerance)
    : task_(task), sequential_(sequential), epsilon_(epsilon), tolerance_(tolerance) {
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

void TimedStates::index_by_trigger() {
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

const pddl::Footprint& TimedStates::footprint(int happening) const {
  if (happening < 0) return til_footprints_[static_cast<std::size_t>(-happening - 1)];
  const auto a = static_cast<std::size_t>(happening / 2);
  return happening % 2 == 0 ? start_footprints_[a] : end_footprints_[a];
}

double TimedStates::objective(const TimedNode& node, double total_time) const {
  if (!task_.metric) return total_time;
  const double v = task_.metric->expression.evaluate(node.state.values, pddl::kUndefined, total_time);
  return task_.metric->minimize ? v : -v;
}

std::string TimedStates::key(const TimedNode& node, bool with_clock, bool timeless) const {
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

bool TimedStates::conflicts_with_last(const TimedNode& node, double time, int happening) const {
  return std::ranges::any_of(node.last, [&](const Happened& other) {
    return time - other.time <= tolerance_ && pddl::interfere(footprint(other.happening), footprint(happening));
  });
}

std::vector<Happened> TimedStates::recent(const TimedNode& node, double time, int happening) const {
  std::vector<Happened> out;
  for (const auto& h : node.last)
    if (time - h.time <= tolerance_) out.push_back(h);
  out.push_back(Happened{happening, time});
  return out;
}

bool TimedStates::conflicts_with_pending(const TimedNode& node, double time, int happening) const {
  for (const auto& p : node.pending) {
    if (std::abs(p.end - time) <= tolerance_ && pddl::interfere(footprint(2 * p.action + 1), footprint(happening)))
      return true;
  }
  for (std::size_t k = node.next_til; k < task_.timed_literals.size(); ++k) {
    const double t = task_.timed_literals[k].time;
    if (t > time + tolerance_) break;
    if (std::abs(t - time) <= tolerance_ && pddl::interfere(footprint(-static_cast<int>(k) - 1), footprint(happening)))
      return true;
  }
  return false;
}

bool TimedStates::invariants_hold(const TimedNode& node) const {
  return std::ranges::all_of(node.pending, [&](const PendingEnd& p) {
    return task_.actions[static_cast<std::size_t>(p.action)].over_all.holds(node.state, p.duration);
  });
}

bool TimedStates::is_goal(const TimedNode& node) const {
  if (!node.pending.empty() || !task_.goal.holds(node.state)) return false;
  // The validator applies no timed literal after the plan's end: a goal
  // reached by waiting for one without acting after it is not a goal there.
  return node.next_til == 0 || task_.timed_literals[node.next_til - 1].time <= node.makespan;
}

double TimedStates::next_event(const TimedNode& node) const {
  double next = kUnreachable;
  if (!node.pending.empty()) next = node.pending.front().end;
  if (node.next_til < task_.timed_literals.size()) next = std::min(next, task_.timed_literals[node.next_til].time);
  return next;
}

std::optional<TimedNode> TimedStates::start(const TimedNode& node, std::size_t a, double next_event) const {
  const auto& action = task_.actions[a];
  if (!action.at_start.holds(node.state)) return std::nullopt;
  const double d = action.durative ? action.duration.evaluate(node.state.values) : 0.0;
  if (std::isnan(d) || (action.durative && d < 0.0)) return std::nullopt;
  if (action.duration_bounds && !(action.duration_bounds->first.evaluate(node.state.values) <=
                                  action.duration_bounds->second.evaluate(node.state.values)))
    return std::nullopt;  // no duration fits between the bounds here
  // Its start and end within the tolerance interfere with each other: no
  // valid plan has it (see pddl::validate).
  if (action.durative && d < tolerance_ && pddl::interfere(start_footprints_[a], end_footprints_[a]))
    return std::nullopt;
  const int start = static_cast<int>(2 * a);
  const double s = node.time + (conflicts_with_last(node, node.time, start) ? epsilon_ : 0.0);
  if (s > next_event) return std::nullopt;  // that event must happen first: advance to it
  if (conflicts_with_pending(node, s, start)) return std::nullopt;
  if (action.durative && conflicts_with_pending(node, s + d, start + 1)) return std::nullopt;
  TimedNode next;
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
    const PendingEnd p{s + d, static_cast<int>(a), d};
    next.pending.insert(std::ranges::upper_bound(next.pending, p.end, {}, &PendingEnd::end), p);
  }
  return next;
}

void TimedStates::start_successors(const TimedNode& node, std::vector<TimedNode>& successors) const {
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

std::optional<TimedNode> TimedStates::advance(const TimedNode& node) const {
  const bool has_til = node.next_til < task_.timed_literals.size();
  if (node.pending.empty() && !has_til) return std::nullopt;
  TimedNode next;
  next.state = node.state;
  next.pending = node.pending;
  next.next_til = node.next_til;
  next.makespan = node.makespan;
  int happening = 0;
  // At one instant, action ends come before timed literals, as in the validator.
  if (!node.pending.empty() && (!has_til || node.pending.front().end <= task_.timed_literals[node.next_til].time)) {
    const PendingEnd p = node.pending.front();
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

std::optional<TimedNode> TimedStates::settle(TimedNode started) const {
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

void TimedStates::expand(const TimedNode& node, std::vector<TimedNode>& successors) const {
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

std::vector<ScheduledEnd> TimedStates::scheduled_ends(const TimedNode& node) const {
  std::vector<ScheduledEnd> ends;
  ends.reserve(node.pending.size());
  for (const auto& p : node.pending) ends.push_back(ScheduledEnd{p.end, p.action});
  return ends;
}

TimedNode TimedStates::initial_node() const {
  TimedNode root;
  root.state = task_.initial;
  root.cost = objective(root, 0.0);
  return root;
}

pddl::PlanStep TimedStates::step_of(const TimedNode& started) const {
  const auto& a = task_.actions[static_cast<std::size_t>(started.action)];
  pddl::PlanStep step{started.start, a.name, a.args, std::nullopt};
  if (a.durative) step.duration = started.duration;
  return step;
}

pddl::Plan TimedStates::extract(const std::vector<TimedNode>& nodes, int index) const {
  pddl::Plan plan;
  for (int i = index; i >= 0; i = nodes[static_cast<std::size_t>(i)].parent)
    if (nodes[static_cast<std::size_t>(i)].action >= 0)
      plan.steps.push_back(step_of(nodes[static_cast<std::size_t>(i)]));
  std::ranges::reverse(plan.steps);
  return plan;
}

}  // namespace mba::planner
