#pragma once

#include "planner/search_phase.hpp"

namespace mba::planner {

// Weighted A* over the timed states, guided by time or by actions, with
// Fast Downward's two queues (helpful successors and all) and lazy
// evaluation; pruned by the bounds against the best plan so far. `last`:
// in anytime runs it goes on past each plan it finds. The three phases
// below are this search with their own guidance and their own ending.
PhaseEnd best_first_search(SearchContext& search, double weight, bool last, Guidance guidance, std::stop_token stop,
                           SearchOutcome& out);

// `first:WEIGHT`: by time, until a first plan; skipped once there is one.
class FirstPlanPhase final : public SearchPhase {
 public:
  explicit FirstPlanPhase(double weight) : weight_(weight) {}
  bool run(SearchContext& search, bool last, std::stop_token stop, SearchOutcome& out) override;
  [[nodiscard]] bool races_to_a_first_plan() const override { return true; }
  PhaseEnd race(SearchContext& search, std::stop_token stop, SearchOutcome& out) override;

 private:
  double weight_;
};

// `greedy:WEIGHT` and `concurrent:WEIGHT`: weighted A* over the number of
// actions (WEIGHT on FF's count of the relaxed plan's actions), as LAMA and
// POPF look for any plan at all, until no plan better than the best so far:
// time plays no part, which is what gets it through domains where the
// search by time drowns (many objects, many equally timed orders). Greedy
// counts the ends still pending as actions to do, and so lets each action
// end before the next: fewest actions. Concurrent counts only actions still
// to start, and so starts every helpful action it can at once: plans whose
// agents work side by side. Unless it is the last phase, it has half of
// what is left (time or expansions): where it cannot find a plan, the next
// one may.
class ByActionsPhase final : public SearchPhase {
 public:
  ByActionsPhase(double weight, Guidance guidance) : weight_(weight), guidance_(guidance) {}
  bool run(SearchContext& search, bool last, std::stop_token stop, SearchOutcome& out) override;
  [[nodiscard]] bool races_to_a_first_plan() const override { return true; }
  PhaseEnd race(SearchContext& search, std::stop_token stop, SearchOutcome& out) override;

 private:
  double weight_;
  Guidance guidance_;
};

// `complete:WEIGHT`: by time, until the space is exhausted, which proves
// the best plan optimal (with WEIGHT 1).
class CompletePhase final : public SearchPhase {
 public:
  explicit CompletePhase(double weight) : weight_(weight) {}
  bool run(SearchContext& search, bool last, std::stop_token stop, SearchOutcome& out) override;

 private:
  double weight_;
};

}  // namespace mba::planner
