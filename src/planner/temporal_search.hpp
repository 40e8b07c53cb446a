#pragma once

#include <memory>
#include <stop_token>
#include <vector>

#include "pddl/ground_task.hpp"
#include "planner/search_context.hpp"
#include "planner/search_options.hpp"
#include "planner/search_phase.hpp"

namespace mba::planner {

// The built-in planner's search: a schedule of phases (search_phase.hpp)
// over one shared context (search_context.hpp). Forward search over timed states, as in Sapa and Temporal Fast
// Downward: a state is the facts at a decision epoch with the action ends still pending; its successors start an
// applicable action now, or advance time to the next pending end or timed literal (so waiting for a window to open is a
// step). Guided by the temporal relaxation, with helpful actions first and lazy evaluation (a state is evaluated when
// expanded, its children queued with its estimate, as in Fast Downward); pruned by admissible bounds against the best
// plan so far, with duplicate states kept at their cheapest.
class TemporalSearch {
 public:
  TemporalSearch(const pddl::GroundTask& task, SearchOptions options);
  SearchOutcome run(std::stop_token stop);

 private:
  // Until a first plan, the schedule's leading phases that look for one
  // take turns (temporal_search.cpp says why).
  void race_to_a_first_plan(std::stop_token stop, SearchOutcome& out);

  SearchContext search_;
  std::vector<std::unique_ptr<SearchPhase>> phases_;  // the schedule, in order
};

}  // namespace mba::planner
