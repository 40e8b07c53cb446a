#include "planner/search_context.hpp"

namespace mba::planner {

SearchContext::SearchContext(const pddl::GroundTask& task, SearchOptions options)
    : task_(task),
      options_(std::move(options)),
      sequential_(task),
      space_(task, sequential_, options_.epsilon, options_.tolerance),
      evaluator_(task, sequential_, space_),
      budget_(options_.deadline, options_.max_expansions) {}

double SearchContext::seconds_since_start() const {
  return std::chrono::duration<double>(Clock::now() - began_).count();
}

void SearchContext::expand_from(const Node& node, int index, std::vector<Node>& successors, SearchOutcome& out) const {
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

double SearchContext::heuristic(const Node& node, Guidance guidance) {
  switch (guidance) {
    case Guidance::Makespan: return node.h;
    case Guidance::ActionsWithPending: return node.h_actions + static_cast<double>(node.pending.size());
    case Guidance::ActionsToStart: return node.h_actions;
  }
  return node.h;
}

std::optional<SearchContext::Node> SearchContext::root_to_search(std::vector<Node>& nodes, SearchOutcome& out) const {
  Node start = space_.initial_node();
  if (!space_.is_goal(start)) return start;
  if (start.cost < out.best_objective - 1e-9) record_plan(nodes, start, out);
  return std::nullopt;
}

void SearchContext::record_plan(std::vector<Node>& nodes, const Node& goal, SearchOutcome& out) const {
  nodes.push_back(goal);
  publish(space_.extract(nodes, static_cast<int>(nodes.size()) - 1), space_.objective(goal, goal.makespan), out);
}

void SearchContext::publish(pddl::Plan plan, double objective, SearchOutcome& out) const {
  out.best = std::move(plan);
  out.best_objective = objective;
  ++out.statistics.plans_found;
  out.statistics.best_plan_seconds = seconds_since_start();
  if (!out.statistics.first_plan_seconds) out.statistics.first_plan_seconds = out.statistics.best_plan_seconds;
  if (options_.on_plan) options_.on_plan(*out.best, out.best_objective);
}

}  // namespace mba::planner
