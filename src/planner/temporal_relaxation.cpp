#include "planner/temporal_relaxation.hpp"

#include "planner/numeric_direction.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

namespace mba::planner {

// Derived rules are nodes of the graph after the actions: a rule "starts"
// once the positive literals of its body hold and gives its head at once.
TemporalRelaxation::TemporalRelaxation(const pddl::GroundTask& task)
    : task_(task), precondition_count_(task.actions.size() + task.derived_rules.size(), 0) {
  index_numeric_conditions();
  needed_by_.resize(task.atom_names.size() + numeric_.size());
  for (std::size_t a = 0; a < task.actions.size(); ++a) {
    const auto& action = task.actions[a];
    const double d = action.duration.is_constant() ? action.duration.value : std::nan("");
    constant_duration_.push_back(action.durative ? d : 0.0);
    // Relaxed: negative conditions are assumed reachable.
    const auto need = [&](const pddl::GroundCondition& c, std::size_t first_numeric, bool at_end) {
      for_each_needed_fact(c, first_numeric, [&](int fact) {
        needed_by_[static_cast<std::size_t>(fact)].push_back(
            Precondition{static_cast<int>(a), at_end ? std::max(0.0, constant_duration_.back()) : 0.0});
        ++precondition_count_[a];
      });
    };
    need(action.at_start, first_numeric_[a][0], false);
    need(action.over_all, first_numeric_[a][1], false);
    need(action.at_end, first_numeric_[a][2], !std::isnan(constant_duration_.back()));
  }
  for (std::size_t r = 0; r < task.derived_rules.size(); ++r) {
    const std::size_t node = task.actions.size() + r;
    constant_duration_.push_back(0.0);
    for (const auto& l : task.derived_rules[r].body.literals) {
      if (!l.positive) continue;
      needed_by_[static_cast<std::size_t>(l.atom)].push_back(Precondition{static_cast<int>(node), 0.0});
      ++precondition_count_[node];
    }
  }
  // A start effect can come before the fact that let its action start (an
  // at-end condition lets the start be a duration earlier): only without
  // such actions is each fact's time final when it leaves the queue.
  settled_in_time_order_ = true;
  for (std::size_t a = 0; a < task.actions.size(); ++a) {
    const auto& action = task.actions[a];
    const bool early_start = !action.at_end.literals.empty() || !action.at_end.numeric.empty();
    const bool start_adds = !action.start_effects.add.empty() || !helps_at_start_[a].empty() ||
                            std::ranges::any_of(action.start_effects.conditional,
                                                [](const pddl::ConditionalEffect& c) { return !c.add.empty(); });
    if (early_start && start_adds && constant_duration_[a] > 0.0) settled_in_time_order_ = false;
  }
  for_each_needed_fact(task.goal, goal_numeric_, [&](int fact) { goal_facts_.push_back(fact); });
  std::ranges::sort(goal_facts_);
  goal_facts_.erase(std::unique(goal_facts_.begin(), goal_facts_.end()), goal_facts_.end());
  goal_left_.assign(needed_by_.size(), 0);
  window_only_ = task.clock_atoms();
  window_needs_.resize(precondition_count_.size());
  for (std::size_t a = 0; a < task.actions.size(); ++a) {
    const auto& action = task.actions[a];
    for (const auto& l : action.at_start.literals)
      if (l.positive && window_only_[static_cast<std::size_t>(l.atom)] != 0)
        window_needs_[a].emplace_back(l.atom, false);
    for (const auto& l : action.over_all.literals)
      if (l.positive && window_only_[static_cast<std::size_t>(l.atom)] != 0)
        window_needs_[a].emplace_back(l.atom, true);
  }
}

void TemporalRelaxation::index_numeric_conditions() {
  for (std::size_t a = 0; a < task_.actions.size(); ++a) {
    const auto& action = task_.actions[a];
    auto& first = first_numeric_.emplace_back();
    const std::array<const pddl::GroundCondition*, 3> conditions{&action.at_start, &action.over_all, &action.at_end};
    for (std::size_t i = 0; i < conditions.size(); ++i) {
      first[i] = numeric_.size();
      for (const auto& n : conditions[i]->numeric) numeric_.push_back(NumericFact{&n, static_cast<int>(a)});
    }
  }
  goal_numeric_ = numeric_.size();
  for (const auto& n : task_.goal.numeric) numeric_.push_back(NumericFact{&n, -1});

  std::vector<std::vector<int>> readers(task_.fluent_names.size());
  for (std::size_t k = 0; k < numeric_.size(); ++k) {
    std::vector<int> fluents;
    numeric_[k].condition->left.collect_fluents(fluents);
    numeric_[k].condition->right.collect_fluents(fluents);
    std::ranges::sort(fluents);
    fluents.erase(std::unique(fluents.begin(), fluents.end()), fluents.end());
    for (const int f : fluents) readers[static_cast<std::size_t>(f)].push_back(static_cast<int>(k));
  }
  helps_at_start_.resize(task_.actions.size());
  helps_at_end_.resize(task_.actions.size());
  for (std::size_t a = 0; a < task_.actions.size(); ++a) {
    const auto& action = task_.actions[a];
    for (const auto& [effects, helps] :
         {std::pair{&action.start_effects, &helps_at_start_[a]}, std::pair{&action.end_effects, &helps_at_end_[a]}}) {
      // Clang before 16 lets no lambda capture a structured binding.
      std::vector<int>& out = *helps;
      effects->for_each_numeric([&](const pddl::NumericEffect& e) {
        for (const int k : readers[static_cast<std::size_t>(e.fluent)])
          if (may_make_true(e, *numeric_[static_cast<std::size_t>(k)].condition)) out.push_back(k);
      });
      std::ranges::sort(out);
      out.erase(std::unique(out.begin(), out.end()), out.end());
    }
  }
}

void TemporalRelaxation::open_windows(const pddl::State& state, double now, std::size_t next_timed_literal) {
  windows_.resize(task_.atom_names.size());
  for (std::size_t atom = 0; atom < windows_.size(); ++atom) {
    if (window_only_[atom] == 0) continue;
    auto& w = windows_[atom];
    w.clear();
    if (state.atoms[atom]) w.push_back(Window{0.0, kUnreachable});
  }
  for (std::size_t i = next_timed_literal; i < task_.timed_literals.size(); ++i) {
    const auto& til = task_.timed_literals[i];
    auto& w = windows_[static_cast<std::size_t>(til.atom)];
    const double t = std::max(0.0, til.time - now);
    const bool open = !w.empty() && w.back().close == kUnreachable;
    if (til.positive && !open) w.push_back(Window{t, kUnreachable});
    if (!til.positive && open) w.back().close = t;
  }
}

double TemporalRelaxation::fit_in_windows(std::size_t action, double start, double duration) const {
  // Raise the start until one window of every needed fact covers it; each
  // raise moves forward through finitely many windows, so this ends.
  for (bool moved = true; moved;) {
    moved = false;
    for (const auto& [atom, over_all] : window_needs_[action]) {
      const double need = over_all ? duration : 0.0;
      const auto& windows = windows_[static_cast<std::size_t>(atom)];
      const auto fits = std::ranges::find_if(
          windows, [&](const Window& w) { return std::max(start, w.open) + need <= w.close + 1e-9; });
      if (fits == windows.end()) return kUnreachable;
      if (fits->open > start) {
        start = fits->open;
        moved = true;
      }
    }
  }
  return start;
}

double TemporalRelaxation::latest_end(int action) const {
  double latest = kUnreachable;
  for (const auto& [atom, over_all] : window_needs_[static_cast<std::size_t>(action)]) {
    if (!over_all) continue;
    const auto& windows = windows_[static_cast<std::size_t>(atom)];
    latest = std::min(latest, windows.empty() ? -kUnreachable : windows.back().close);
  }
  return latest;
}

void TemporalRelaxation::achieve(int atom, double time, int action) {
  auto& t = fact_time_[static_cast<std::size_t>(atom)];
  if (time >= t) return;
  t = time;
  supporter_[static_cast<std::size_t>(atom)] = Supporter{action};
  heap_.emplace_back(time, atom);
  std::ranges::push_heap(heap_, std::greater<>{});
}

RelaxedEstimate TemporalRelaxation::estimate(const pddl::State& state, double now,
                                             std::span<const ScheduledEnd> pending, std::size_t next_timed_literal,
                                             std::span<const char> usable) {
  const double last_pending = start_graph(state, now, pending, next_timed_literal);
  for (std::size_t a = 0; a < precondition_count_.size(); ++a)
    if (unmet_[a] == 0) fire(a, usable);
  settle(usable);
  return relaxed_plan(last_pending);
}

double TemporalRelaxation::start_graph(const pddl::State& state, double now, std::span<const ScheduledEnd> pending,
                                       std::size_t next_timed_literal) {
  const std::size_t atoms = task_.atom_names.size();
  const std::size_t actions = task_.actions.size();
  const std::size_t nodes = precondition_count_.size();  // the actions, then the derived rules
  fact_time_.assign(atoms + numeric_.size(), kUnreachable);
  supporter_.assign(atoms + numeric_.size(), Supporter{});
  unmet_ = precondition_count_;
  earliest_start_.assign(nodes, 0.0);
  relaxed_start_.assign(nodes, kUnreachable);
  duration_.assign(nodes, 0.0);
  heap_.clear();
  for (std::size_t a = 0; a < actions; ++a) {
    const double d =
        std::isnan(constant_duration_[a]) ? task_.actions[a].duration.evaluate(state.values) : constant_duration_[a];
    duration_[a] = d;
  }
  for (std::size_t i = 0; i < atoms; ++i)
    if (state.atoms[i]) achieve(static_cast<int>(i), 0.0, -1);
  for (std::size_t k = 0; k < numeric_.size(); ++k) {
    const NumericFact& n = numeric_[k];
    const double d = n.node >= 0 ? duration_[static_cast<std::size_t>(n.node)] : pddl::kUndefined;
    if (n.condition->holds(state.values, d)) achieve(numeric_fact(k), 0.0, -1);
  }
  double last_pending = 0.0;
  for (const auto& p : pending) {
    last_pending = std::max(last_pending, p.time - now);
    const double at = std::max(0.0, p.time - now);
    // A (when ...) is taken as met: the relaxation stays optimistic.
    task_.actions[static_cast<std::size_t>(p.action)].end_effects.for_each_add([&](int add) { achieve(add, at, -1); });
    for (const int k : helps_at_end_[static_cast<std::size_t>(p.action)])
      achieve(numeric_fact(static_cast<std::size_t>(k)), at, -1);
  }
  for (std::size_t i = next_timed_literal; i < task_.timed_literals.size(); ++i) {
    const auto& til = task_.timed_literals[i];
    if (til.positive) achieve(til.atom, std::max(0.0, til.time - now), -1);
  }
  open_windows(state, now, next_timed_literal);
  return last_pending;
}

void TemporalRelaxation::fire(std::size_t node, std::span<const char> usable) {
  const std::size_t actions = task_.actions.size();
  if (node >= actions) {
    relaxed_start_[node] = earliest_start_[node];
    achieve(task_.derived_rules[node - actions].head, earliest_start_[node], static_cast<int>(node));
    return;
  }
  if (!usable.empty() && usable[node] == 0) return;
  const double d = duration_[node];
  if (std::isnan(d) || d < 0.0) return;
  const double start =
      window_needs_[node].empty() ? earliest_start_[node] : fit_in_windows(node, earliest_start_[node], d);
  relaxed_start_[node] = start;
  if (start == kUnreachable) return;
  const auto& action = task_.actions[node];
  const int by = static_cast<int>(node);
  action.start_effects.for_each_add([&](int add) { achieve(add, start, by); });
  action.end_effects.for_each_add([&](int add) { achieve(add, start + d, by); });
  for (const int k : helps_at_start_[node]) achieve(numeric_fact(static_cast<std::size_t>(k)), start, by);
  for (const int k : helps_at_end_[node]) achieve(numeric_fact(static_cast<std::size_t>(k)), start + d, by);
}

void TemporalRelaxation::settle(std::span<const char> usable) {
  // Where facts are settled in the order of their times, the graph is
  // done once the last goal fact is: what comes later cannot change the
  // goal's time or its relaxed plan (POPF stops there too).
  goal_left_.assign(goal_left_.size(), 0);
  std::size_t goals_left = goal_facts_.size();
  for (const int g : goal_facts_) goal_left_[static_cast<std::size_t>(g)] = 1;
  while (!heap_.empty()) {
    std::ranges::pop_heap(heap_, std::greater<>{});
    const auto [time, atom] = heap_.back();
    heap_.pop_back();
    if (time > fact_time_[static_cast<std::size_t>(atom)]) continue;  // a stale entry
    if (goal_left_[static_cast<std::size_t>(atom)] != 0) {
      goal_left_[static_cast<std::size_t>(atom)] = 0;
      if (--goals_left == 0 && settled_in_time_order_) break;
    }
    for (const auto& need : needed_by_[static_cast<std::size_t>(atom)]) {
      const auto a = static_cast<std::size_t>(need.action);
      if (unmet_[a] <= 0) continue;
      earliest_start_[a] = std::max(earliest_start_[a], time - need.offset);
      if (--unmet_[a] == 0) fire(a, usable);
    }
  }
}

RelaxedEstimate TemporalRelaxation::relaxed_plan(double last_pending) {
  const std::size_t actions = task_.actions.size();
  RelaxedEstimate estimate;
  in_plan_.assign(precondition_count_.size(), 0);
  double goal_time = last_pending;
  std::vector<int> open;
  for_each_needed_fact(task_.goal, goal_numeric_, [&](int fact) {
    goal_time = std::max(goal_time, fact_time_[static_cast<std::size_t>(fact)]);
    open.push_back(fact);
  });
  if (task_.goal.never || goal_time == kUnreachable) return estimate;
  estimate.earliest_goal = goal_time;

  // The relaxed plan: the earliest supporter of each goal, recursively.
  double total = 0.0;
  while (!open.empty()) {
    const int atom = open.back();
    open.pop_back();
    const int a = supporter_[static_cast<std::size_t>(atom)].action;
    if (a < 0 || in_plan_[static_cast<std::size_t>(a)] != 0) continue;
    in_plan_[static_cast<std::size_t>(a)] = 1;
    if (static_cast<std::size_t>(a) >= actions) {  // a derived rule: what its body needs
      for (const auto& l : task_.derived_rules[static_cast<std::size_t>(a) - actions].body.literals)
        if (l.positive) open.push_back(l.atom);
      continue;
    }
    ++estimate.relaxed_actions;
    total += duration_[static_cast<std::size_t>(a)];
    const auto& action = task_.actions[static_cast<std::size_t>(a)];
    const auto& first = first_numeric_[static_cast<std::size_t>(a)];
    for_each_needed_fact(action.at_start, first[0], [&](int fact) { open.push_back(fact); });
    for_each_needed_fact(action.over_all, first[1], [&](int fact) { open.push_back(fact); });
    for_each_needed_fact(action.at_end, first[2], [&](int fact) { open.push_back(fact); });
  }
  estimate.relaxed_plan = std::max(total, last_pending);
  return estimate;
}

}  // namespace mba::planner
